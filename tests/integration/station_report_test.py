"""rotorwash-station report FILE.sqlite --plots DIR (issue 12): gnuplot PNGs
from a recording, no daemon needed.

A short driven-clock run (a UH-60A hovering at 15 ft, a 0.2 kg and a 600 kg
box, a slung cable, a person, a standing flow query; inputs recorded) is
recorded to SQLite; the daemon is stopped, then `report` draws the six
plots. Each PNG is read back (png_reader.py) and must be 1000 x 700 pixels
with its data drawn: pixels of gnuplot's first line colours (#9400d3,
#009e73, #56b4e9) in the line plots, and in the hazard map the index
colours of the cells under the hover: index 0 (#3a9d3a) far out and 2
(#f08a1c) within 1.5 R, where the 133 N contour lies (uh60_hover_test.py),
and black contour lines. A recording with no samples (a watch of an empty
domain) gives no PNG and says why for each plot; a bad command line exits 2."""
import os

from png_reader import read_png
from station_harness import Harness, hover_script_head

h = Harness()

script = hover_script_head() + """\
personnel:
  - {person_id: marshal, position: [0, 20, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  - wait: {status: RUNNING, timeout_s: 15}
  - flow_query: {query_id: profile, points: [[12.27, 0, 0.5], [12.27, 0, 1.0], [20, 0, 0.5]]}
  - advance: 1
  - objects:
      - {object_id: box_light, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 0.2,
         initial_position: [12.27, 0, 0.375]}
      - {object_id: box_heavy, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 600,
         initial_position: [-12.27, 0, 0.375]}
      - {object_id: sling, shape: CABLE, dimensions: [0.0127, 0, 3.048], mass_kg: 2,
         cable_segments: 10, attached_to: h60}
  - advance: 2.5
"""

rec = h.path("run.sqlite")
daemon = h.start_daemon(h.daemon_config(clock="driven", grid_hz=2))
rc = h.wait(h.start_station("crew", script, record=rec,
                            extra=["--record-inputs", "--skip", "wake_geometry"]), 120)
h.check(rc == 0, "station ran its script (exit %s): %s" % (rc, h.tail("crew.err", 5).strip()))
h.stop(daemon)

plots = h.path("plots")
rc = h.wait(h.start_tool("report", ["report", rec, "--plots", plots]), 120)
h.check(rc == 0, "report exit 0 (%s): %s" % (rc, h.tail("report.err", 5).strip()))
LINES = ("9400d3", "009e73", "56b4e9")
# (png, colours, pixels at least), counted left of x = 800 px, where the
# plot is (the legend is outside on the right): a drawn line covers
# hundreds of pixels, an empty plot none.
expect = [("object_height.png", LINES, 100), ("ground_tracks.png", LINES, 100),
          ("cable_deflection.png", LINES[:1], 100), ("outwash.png", LINES[:1], 100),
          ("realtime_fraction.png", LINES[:2], 100)]
for png, colours, least in expect:
    path = os.path.join(plots, png)
    if not h.check(os.path.exists(path), "%s written" % png):
        continue
    w, ht, c = read_png(path, columns=800)
    drawn = sum(c[k] for k in colours)
    h.check((w, ht) == (1000, 700) and drawn >= least,
            "%s: %d x %d, %d pixels of its line colours (>= %d), %d colours" % (png, w, ht, drawn, least, len(c)))
path = os.path.join(plots, "hazard_map.png")
if h.check(os.path.exists(path), "hazard_map.png written"):
    w, ht, c = read_png(path)
    # The map is 60 x 60 cells drawn on about 590 x 590 pixels: a cell is
    # about 100 pixels, so 1000 pixels are ten cells.
    h.check((w, ht) == (1000, 700) and c["3a9d3a"] > 1000 and c["f08a1c"] > 1000 and c["000000"] > 1000,
            "hazard_map.png: %d x %d, index 0 %d px, index 2 %d px, boundaries (black) %d px" %
            (w, ht, c["3a9d3a"], c["f08a1c"], c["000000"]))
h.check(os.path.exists(os.path.join(plots, "report.gp")), "the gnuplot script is left for re-use")

# An empty recording: every plot skipped with its reason, no PNG.
empty = h.path("empty.sqlite")
rc = h.wait(h.start_tool("watch", ["watch", "--record", empty, "--domain", str(h.domain + 1),
                                   "--dds-profile", h.profile, "--duration", "0.5"]), 30)
h.check(rc == 0, "watch --duration 0.5 on an empty domain exits 0 (%s)" % rc)
empty_plots = h.path("empty_plots")
rc = h.wait(h.start_tool("report_empty", ["report", empty, "--plots", empty_plots]), 60)
out = open(h.path("report_empty.out")).read()
pngs = [f for f in os.listdir(empty_plots) if f.endswith(".png")] if os.path.isdir(empty_plots) else []
h.check(rc == 0 and out.count("skipped") == 6 and not pngs,
        "empty recording: exit %s, %d plots skipped with a reason, %d PNGs" % (rc, out.count("skipped"), len(pngs)))

for i, (args, what) in enumerate([(["report", rec], "no --plots"),
                                  (["report", "--plots", plots], "no recording"),
                                  (["report", h.write("x.db", "plain text\n"), "--plots", plots], "not a recording")]):
    rc = h.wait(h.start_tool("bad%d" % i, args), 20)
    err = h.tail("bad%d.err" % i, 3).strip()
    h.check(rc == 2 and err != "", "%s: exit 2 with a message (%s: %s)" % (what, rc, err.splitlines()[0] if err else ""))
h.finish()

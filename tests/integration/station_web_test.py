"""rotorwash-station's web view in a real browser: a driven-clock rotorwashd,
a station playing a UH-60A that flies slowly along x with a cable on its hook
(weighing 1 N, as in cable_swing_test.py, so that its wash leaves the cable
hanging) and a person on the ground, served with `--web 0`, and headless Chromium
(Debian's chromium) loading the page twice. Each load is dumped after a
virtual-time budget (which runs only while no fetch is pending, so the page
asks for event streams that end after 1 s and reconnect); the page writes what it drew into the DOM
(web/index.html): the status must read RUNNING, the canvas must be painted
over the grid's area, and the cable's object marker must have moved between
two dumps (the hook moves at 0.5 m/s, the dumps are seconds apart).
Skipped (exit 77) without chromium."""
import html.parser
import os
import re
import shutil
import subprocess
import sys
import time

from station_harness import Harness

CHROMIUM = shutil.which("chromium")
if CHROMIUM is None:
    print("station_web: SKIPPED: no chromium on PATH (Debian package chromium, docker/install-deps.sh)")
    sys.exit(77)

h = Harness()

# A 24 x 24 m grid of 1 m cells (576 cells) and a hub 25 m up (above 2.5 R:
# an 8-turn wake) keep the daemon's frames short, so that it stays RUNNING
# (an overrun makes it DEGRADED) even on a loaded machine.
GRID_N = 24
with open(os.path.join(h.source_dir, "config", "hazard.yaml")) as f:
    hazard = f.read()
hazard = re.sub(r"extent_x_m: *[0-9.]+", "extent_x_m: %d.0" % GRID_N, hazard)
hazard = re.sub(r"extent_y_m: *[0-9.]+", "extent_y_m: %d.0" % GRID_N, hazard)
hazard_path = h.write("hazard.yaml", hazard)
# One evaluation thread: on a machine shared by many jobs a second thread's
# stalls make more overruns than it saves.
config = h.daemon_config(clock="driven", grid_hz=2, status_hz=4).replace(
    os.path.join(h.source_dir, "config", "hazard.yaml"), hazard_path).replace(
    "frame:\n  clock: driven\n", "frame:\n  clock: driven\n  threads: 1\n")
assert "threads: 1" in config

# The aircraft flies to and fro between x = -8 and 8 m at 0.5 m/s, for
# the whole run: the hook, hence the cable, moves this fast.
SPEED = 0.5
LEG_S = 16 / SPEED
script = """
clock: driven
rate_hz: 20
wait_for_daemon_s: 15
aircraft:
  - id: h60
    type: UH-60A
    weight_n: 1
    keyframes:
%s
personnel:
  - {person_id: marshal, position: [6, 6, 0], heading_rad: 0}
steps:
  # The aircraft first: a cable written before its aircraft is known starts
  # at its initial_position and is yanked to the hook.
  - advance: 0.5
  - objects:
      - {object_id: sling, shape: CABLE, dimensions: [0.0254, 0, 3.048], mass_kg: 5,
         cable_segments: 10, attached_to: h60}
  - until: 600
""" % "\n".join("      - {t: %g, position: [%d, 0, 25]}" % (k * LEG_S, -8 if k % 2 == 0 else 8)
               for k in range(int(600 / LEG_S) + 1))

daemon = h.start_daemon(config)
station = h.start_station("crew", script, extra=["--web", "0", "--view", "plain",
                                                  "--skip", "wake_geometry"])

# The station names its web view's address on stderr.
url = None
deadline = time.monotonic() + 30
while url is None and time.monotonic() < deadline and station.poll() is None:
    m = re.search(r"web view at (http://127\.0\.0\.1:[0-9]+/)", h.tail("crew.err", 50))
    url = m.group(1) if m else None
    time.sleep(0.1)
h.check(url is not None, "the station serves its web view (%s)" % url)


class Dom(html.parser.HTMLParser):
    """The body's data attributes and the object rows' data attributes."""

    def __init__(self, text):
        super().__init__()
        self.body, self.objects = {}, {}
        self.feed(text)

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.body = a
        elif tag == "tr" and "data-object" in a:
            self.objects[a["data-object"]] = a


def dump(n):
    """Loads the page in a fresh headless Chromium; returns the parsed DOM."""
    profile = h.path("chromium-profile-%d" % n)
    shutil.rmtree(profile, ignore_errors=True)
    os.makedirs(profile)
    argv = [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
            "--no-first-run", "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--user-data-dir=" + profile, "--virtual-time-budget=3000",
            "--dump-dom", url + "?max_s=1"]
    h.log("chromium dump %d" % n)
    with open(h.path("chromium-%d.err" % n), "w") as err:
        p = subprocess.run(argv, stdout=subprocess.PIPE, stderr=err, timeout=90, text=True)
    with open(h.path("dom-%d.html" % n), "w") as f:
        f.write(p.stdout)
    h.check(p.returncode == 0, "chromium dump %d exited %d" % (n, p.returncode))
    return Dom(p.stdout)


def wait_running(timeout=30):
    """Waits until the station's latest plain status line reports the daemon
    RUNNING with a grid."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        lines = [l for l in h.tail("crew.out", 5).splitlines() if " frame " in l]
        if lines and re.search(r" RUNNING .*\| grid ", lines[-1]):
            return True
        time.sleep(0.2)
    return False


if url is not None:
    h.check(wait_running(), "the station saw the daemon RUNNING and a hazard grid")
    # A frame that overruns its period (a loaded machine) makes the daemon
    # DEGRADED until it has been quiet 5 s with a p99 real-time fraction
    # below 0.8: load again, up to 3 times, once the station sees RUNNING.
    for attempt in range(3):
        first = dump(1 + attempt)
        b = first.body
        if b.get("data-state") == "RUNNING":
            break
        h.log("the page shows %r; loading it again once the daemon is RUNNING" % b.get("data-state"))
        wait_running()
    h.check(b.get("data-state") == "RUNNING",
            "the page shows RUNNING (data-state %r; the station's last line: %s)"
            % (b.get("data-state"), h.tail("crew.out", 1).strip()))
    h.check(b.get("data-grid-cells") == str(GRID_N * GRID_N),
            "the page drew the %d-cell grid (data-grid-cells %r)" % (GRID_N * GRID_N, b.get("data-grid-cells")))
    # The grid fills (800 - 2 * 24)^2 of the 800^2 canvas, 88 %; the painted
    # count is taken on a 4 px lattice (200 x 200 = 40000 points).
    painted = int(b.get("data-painted", "0"))
    h.check(painted > 0.8 * 40000, "the canvas is painted (%d of 40000 lattice points)" % painted)
    sling1 = first.objects.get("sling")
    h.check(sling1 is not None and "data-px" in sling1, "the cable's marker is drawn (%s)" % sling1)
    # A later dump, once the sim time has moved on (the hook moves 0.5 m per
    # sim second; 1 m is far above the cable's swing about it). A dump that
    # straddles a turn may show less: then compare the next with this one.
    moved = None
    prev = sling1
    for attempt in range(4):
        time.sleep(3)
        later = dump(10 + attempt).objects.get("sling")
        if prev and later and abs(float(later["data-x"]) - float(prev["data-x"])) > 1.0:
            moved = (prev, later)
            break
        prev = later or prev
    h.check(moved is not None, "the cable's marker moved more than 1 m between two dumps")
    if moved:
        a, b2 = moved
        dx = float(b2["data-x"]) - float(a["data-x"])
        dpx = float(b2["data-px"]) - float(a["data-px"])
        h.log("the cable moved %.2f m along x, its marker %.1f px" % (dx, dpx))
        # 752 px span the 24 m grid: 31.3 px per metre, the same direction as x.
        h.check(abs(dpx - dx * 752 / GRID_N) < 2.0,
                "its marker moved %.1f px on the canvas for %.2f m (31.3 px/m)" % (dpx, dx))

rc = h.stop(station, timeout=15)
h.check(rc is not None, "the station stopped on SIGTERM (exit %s)" % rc)
h.stop(daemon)
h.finish()

"""rotorwashd end to end, driven clock in lockstep: 100 objects (issue 10's
real-time load: a UH-60A hovering at 15 ft with 100 objects) all get a pose
every frame and ServerStatus counts all of them. (Fast DDS's default
resource limits hold 10 instances per reader and writer: a daemon that does
not lift them serves 10 objects and drops the others silently.)"""
import math

from station_harness import Harness, hover_script_head

h = Harness()

N = 100
SIM_S = 1.5
lines = []
for i in range(N):
    # Rings of 25 at 15, 20, 25, 30 m: outside the disk, inside the grid.
    r = 15.0 + 5.0 * (i // 25)
    a = 2 * math.pi * (i % 25) / 25
    lines.append("      - {object_id: crate%03d, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 200,"
                 " initial_position: [%.4f, %.4f, 0.25]}" % (i, r * math.cos(a), r * math.sin(a)))
script = hover_script_head() + """steps:
  - objects:
%s
  - advance: %g
""" % ("\n".join(lines), SIM_S)

daemon = h.start_daemon(h.daemon_config(clock="driven", grid_hz=1))
rc = h.wait(h.start_station("crew", script, extra=["--skip", "wake_geometry,hazard_grid"]), 120)
h.check(rc == 0, "station ran its script (exit %s): %s" % (rc, h.tail("crew.err", 5).strip()))
h.stop(daemon)

frames = {}
for s in h.read("crew", "object_pose"):
    frames.setdefault(s["object_id"], set()).add(s["frame"])
h.check(len(frames) == N, "poses of %d of the %d objects" % (len(frames), N))
if frames:
    last = max(max(f) for f in frames.values())
    first = max(min(f) for f in frames.values())
    gaps = {o: sorted(set(range(first, last + 1)) - f) for o, f in frames.items()}
    bad = {o: g[:5] for o, g in gaps.items() if g}
    h.check(last - first >= 0.8 * 17.19 * SIM_S and not bad,
            "every object a pose every frame %d..%d (%d with gaps: %s)" % (first, last, len(bad), list(bad.items())[:3]))
counts = [s["object_count"] for s in h.read("crew", "server_status")]
h.check(counts and max(counts) == N, "ServerStatus.object_count reaches %d (%s)" % (N, sorted(set(counts))))
h.finish()

"""rotorwashd end to end, realtime clock: a station hovers a UH-60A at 15 ft
over one box, publishing at 30 Hz of wall time. Over 10 s of receive time,
the daemon's published frame rate (ObjectPose frame numbers per second) is
the UH-60A's blade-passage rate, 4 x 27 rad/s / 2 pi = 17.189 Hz, within 1 %."""
from station_harness import Harness, hover_script_head

h = Harness()

BLADE_PASSAGE_HZ = 4 * 27.0 / (2 * 3.141592653589793)
WINDOW_S = 10.0

script = hover_script_head(clock="realtime", rate_hz=30, lockstep=False) + """steps:
  - objects:
      - {object_id: box, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 600,
         initial_position: [15, 0, 0.375]}
  - wait: {topic: object_pose, count: 1, timeout_s: 10}
  - log: "window"
  - wait: {seconds: %g, timeout_s: %g}
""" % (WINDOW_S + 0.5, WINDOW_S + 5)

daemon = h.start_daemon(h.daemon_config(clock="realtime"))
rc = h.wait(h.start_station("crew", script, extra=["--skip", "wake_geometry"]), 60)
h.check(rc == 0, "station ran its script (exit %s): %s" % (rc, h.tail("crew.err", 5).strip()))
h.stop(daemon)

steps = h.read("crew", "station")
window = next((s for s in steps if s["what"] == "log window"), None)
poses = [s for s in h.read("crew", "object_pose") if s["object_id"] == "box"]
if window and poses:
    w = [s for s in poses if s["rt"] >= window["rt"]]
    if len(w) > 2:
        span = w[-1]["rt"] - w[0]["rt"]
        rate = (w[-1]["frame"] - w[0]["frame"]) / span
        h.check(span >= WINDOW_S, "measured over %.2f s of receive time" % span)
        h.check(abs(rate / BLADE_PASSAGE_HZ - 1) < 0.01,
                "published frame rate %.3f Hz vs blade passage %.3f Hz (%.2f %%, within 1 %%)"
                % (rate, BLADE_PASSAGE_HZ, 100 * (rate / BLADE_PASSAGE_HZ - 1)))
        frames = [s["frame"] for s in w]
        h.check(len(set(frames)) == len(frames) and sorted(frames) == frames,
                "frames increase (%d poses)" % len(frames))
    # The status of the window (the station's disposal at its end sends the
    # daemon back to its idle rate).
    status = [s for s in h.read("crew", "server_status") if window["rt"] < s["rt"] <= poses[-1]["rt"]]
    if status:
        h.check(abs(status[-1]["frame_rate_hz"] / BLADE_PASSAGE_HZ - 1) < 0.01,
                "ServerStatus.frame_rate_hz %.3f" % status[-1]["frame_rate_hz"])
else:
    h.fail("no window or no poses")
h.finish()

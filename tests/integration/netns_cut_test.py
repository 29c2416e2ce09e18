"""Faults across a real network (issue 13): a station's link cut for 5 s.

rotorwashd (realtime clock, no aircraft: idle frames at 20 Hz) runs in its
own network namespace with station 1 ("cut") and station 2 ("clean") on
their own links (netns_lab). Station 1 writes 19 boxes; once both stations
listen, the test cuts station 1's link (its veth down), station 2 adds a
a 20th box meanwhile, and after 5 s the link comes back. Checks:
- the cut is real: station 1 receives nothing while it lasts;
- the daemon does not stall: station 2 gets the poses of at least 90 % of
  the 100 frames of the 5 s (20 Hz), and no gap between frames over 0.5 s;
- station 1 is back to the current state within 2 s of the restore: poses of
  every box, the one added during the cut among them, a hazard grid (2 Hz)
  and a ServerStatus (1 Hz) made after the restore;
- the daemon's memory does not grow: VmRSS after the cut (and 3 s of
  recovery) is at most 512 kB above VmRSS before it. What the daemon sends
  the cut station in 5 s is about 0.5 MB (poses of 20 boxes at 20 Hz,
  ~150 B each: 0.3 MB; ten 18 kB grids; statuses), so a daemon that queued
  it for the absent station would fail; the writers' keep-last histories
  bound what it may hold (one pose per box, one grid, one status, 100
  events). Typical growth measured: under 100 kB."""
import time

from netns_lab import NetLab
from station_harness import Harness

h = Harness()
lab = NetLab(h)

config = h.daemon_config(clock="realtime", grid_hz=2, status_hz=1).replace(
    "  clock: realtime\n", "  clock: realtime\n  idle_rate_hz: 20\n", 1)
daemon = h.start_daemon(config, netns=lab.daemon_ns, profile=lab.profile("daemon"))


def box(name, x):
    return ("      - {object_id: %s, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 20,"
            " initial_position: [%g, 5, 0.25]}\n" % (name, x))


cut = h.start_station("cut", """
clock: realtime
wait_for_daemon_s: 30
steps:
  - objects:
%s  - wait: {topic: object_pose, count: 10, timeout_s: 20}
  - log: "cut listening"
  - wait: {seconds: 14, timeout_s: 40}
  - end: {dispose: false}
""" % "".join(box("box%d" % k, k - 9.5) for k in range(19)),
    netns=lab.station_ns(1), profile=lab.profile("station1"))
clean = h.start_station("clean", """
clock: realtime
wait_for_daemon_s: 30
steps:
  - wait: {topic: object_pose, count: 10, timeout_s: 20}
  - log: "clean listening"
  - command: "i=0; while [ ! -e link_cut ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i+1)); done; [ -e link_cut ]"
  - objects:
%s  - log: "box_new written"
  - wait: {seconds: 12, timeout_s: 40}
  - end: {dispose: false}
""" % box("box_new", 9.5), netns=lab.station_ns(2), profile=lab.profile("station2"))
h.wait_for_step("cut", "cut listening", timeout=30)
h.wait_for_step("clean", "clean listening", timeout=30)


def rss_kb(pid):
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return None


time.sleep(2.0)  # Warm-up: every writer and reader matched, histories filled.
rss_before = rss_kb(daemon.pid)
lab.cut(1)
t_cut = time.time()
h.write("link_cut", "")
h.log("link of station 1 cut; daemon VmRSS %d kB" % rss_before)
time.sleep(5.0)
# The link is up before lab.restore returns (the ip process still has to
# exit): the first samples arrived 1.5 ms before t_restore in one run, so
# the cut ends, and the recovery starts, at t_up.
t_up = time.time()
lab.restore(1)
t_restore = time.time()
h.log("link of station 1 restored after %.2f s" % (t_restore - t_cut))
time.sleep(3.0)
rss_after = rss_kb(daemon.pid)
h.log("daemon VmRSS %d kB 3 s after the restore" % rss_after)

h.check(h.wait(cut, 40) == 0, "station 1 ran its script")
h.check(h.wait(clean, 40) == 0, "station 2 ran its script")
h.stop(daemon)

topics = ("object_pose", "hazard_grid", "server_status", "event")
got1 = {t: h.read("cut", t) for t in topics}
got2 = {t: h.read("clean", t) for t in topics}

during = [s for t in topics for s in got1[t] if t_cut + 0.1 < s["wall"] < t_up]
h.check(not during, "station 1 received nothing while its link was cut (%d samples)" % len(during))

frames = {}
for s in got2["object_pose"]:
    if t_cut <= s["wall"] <= t_restore:
        frames.setdefault(s["frame"], s["wall"])
walls = sorted(frames.values())
gaps = [b - a for a, b in zip([t_cut] + walls, walls + [t_restore])]
h.check(len(frames) >= 90 and max(gaps) <= 0.5,
        "the daemon kept making frames during the cut: station 2 got poses of %d frames in %.1f s"
        " (20 Hz: 100), longest gap %.2f s" % (len(frames), t_restore - t_cut, max(gaps)))

names = ["box%d" % k for k in range(19)] + ["box_new"]
back = {}
for s in got1["object_pose"]:
    if s["wall"] >= t_up:
        back.setdefault(s["object_id"], s["wall"] - t_up)
late = max([back.get(n, float("inf")) for n in names])
h.check(late <= 2.0, "station 1 got poses of all %d boxes (box_new, added during the cut, among"
        " them) at most %.2f s after the restore (want <= 2 s; missing %s)"
        % (len(names), late, [n for n in names if n not in back]))
for topic in ("hazard_grid", "server_status"):
    # Made after the restore: a frame at least that of station 2's first
    # sample received after it.
    first2 = [s["frame"] for s in got2[topic] if s["wall"] >= t_up]
    back = [s["wall"] for s in got1[topic]
            if first2 and s["frame"] >= first2[0] and s["wall"] >= t_up]
    h.check(back and back[0] - t_up <= 2.0,
            "station 1 got a %s made after the restore %.2f s after it (want <= 2 s)"
            % (topic, (back[0] - t_up) if back else float("inf")))

h.check(rss_after - rss_before <= 512,
        "the daemon's memory did not grow over the cut: VmRSS %d kB before, %d kB after (%+d kB,"
        " tolerance 512 kB)" % (rss_before, rss_after, rss_after - rss_before))
h.finish()

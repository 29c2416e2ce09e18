"""Soak: rotorwashd in realtime clock serving many stations at once for a
bounded time (issue 13, "Load and soak"). Each of RW_SOAK_STATIONS stations
(default 32, separate rotorwash-station processes, one DDS participant each)
writes its own boxes, one person and one standing flow query, and one bad
object (negative mass); station 0 also flies the UH-60A h60 hovering at 15 ft
with a cable under it. After every station is ready, all hold for
RW_SOAK_S seconds (default 10: the ctest; `RW_SOAK_S=3600` for the long run,
tests/integration/README.md "Soak"). Checked over the window in which every
station was ready and none had ended:

- nothing lost: every station got a pose of every object in every frame of
  the window, the FlowResult of its own query and the PersonnelHazard of its
  own person in every frame, and the WARNING event naming its own bad
  object (the long run records only counts, see COUNT_ONLY);
- the daemon counts every good object (ServerStatus.object_count);
- memory flat: the daemon's VmRSS (sampled every second) grows less than
  RSS_GROWTH after the warm-up;
- frame rate: either held (overruns under 0.1 % of the window's frames and
  frame numbers advancing at the UH-60A's blade-passage rate within 1 %), or
  DEGRADED as the README documents it (the state and its WARNING event
  reach every station);
- every station exits 0.

RW_SOAK_FILTER=1: every station reads object_pose, cable_state,
personnel_hazard and flow_result through a content filter (rotorwash-station
--filter) that passes its own objects and cable, the start signal "go", its
own person and its own query only; the checks then cover what each station
subscribed to (ServerStatus still counts every object).

It prints a summary table (stations, objects, frames, rates, RSS, and the
CPU seconds per second of the stations and of the daemon over the window,
from /proc/PID/stat).
"""
import json
import os
import threading
import time

from station_harness import Harness

h = Harness()

N_STATIONS = int(os.environ.get("RW_SOAK_STATIONS", "32"))
BOXES_PER_STATION = int(os.environ.get("RW_SOAK_BOXES", "2"))
# Cables of 20 links: the first hangs from station 0's aircraft, the others
# (one each from stations 1..) lie on the ground on a 12 m circle, as in
# rotorwash-bench-dds. Issue 13's soak: RW_SOAK_BOXES=16 RW_SOAK_CABLES=10.
N_CABLES = max(1, min(int(os.environ.get("RW_SOAK_CABLES", "1")), N_STATIONS))
WINDOW_S = float(os.environ.get("RW_SOAK_S", "10"))
FILTERED = os.environ.get("RW_SOAK_FILTER", "0") == "1"
# A long run would write gigabytes of per-frame JSON (every station gets
# every pose, hazard and flow result): beyond 2 min the stations only count
# those topics (summary.json) and the check is on counts.
COUNT_ONLY = WINDOW_S > 120
BLADE_PASSAGE_HZ = 4 * 27.0 / (2 * 3.141592653589793)
HUB_Z = 4.572
QUERY_POINTS = 4
# Warm-up: the first quarter of the window (at least 5 s) is not judged for
# memory: Fast DDS grows its histories and the daemon its buffers to the
# steady-state load then.
WARMUP_S = max(5.0, 0.25 * WINDOW_S)
# The bound for a 10-min soak is 1 %. A short window cannot see a
# small leak (one pose sample, ~200 B, per object per frame is 13 kB a
# frame: 0.2 % of the ~50 MB daemon per 10 frames, and an overloaded daemon
# makes 2 to 4 frames a second), so the ctest's 10 % catches only gross
# leaks (5 MB in 5 s) while the daemon still grows its buffers; the long run
# is the memory check.
RSS_GROWTH = 0.01 if WINDOW_S >= 300 else 0.10


def station_script(i):
    """Station i's script: boxes on a ring of radius 20..35 m, a person and a
    query on a ring of 25 m, a bad object; ready; hold WINDOW_S + margin."""
    import math
    lines = []
    for b in range(BOXES_PER_STATION):
        k = i * BOXES_PER_STATION + b
        n = N_STATIONS * BOXES_PER_STATION
        r = 20.0 + 5.0 * (k % 4)
        a = 2 * math.pi * k / n
        lines.append("      - {object_id: s%02d_box%d, shape: BOX, dimensions: [0.5, 0.5, 0.5],"
                     " mass_kg: 200, initial_position: [%.3f, %.3f, 0.25]}"
                     % (i, b, r * math.cos(a), r * math.sin(a)))
    a = 2 * math.pi * (i + 0.5) / N_STATIONS
    px, py = 25.0 * math.cos(a), 25.0 * math.sin(a)
    pts = ", ".join("[%.3f, %.3f, %g]" % (px, py, 0.5 + 0.5 * j) for j in range(QUERY_POINTS))
    head = "clock: realtime\nrate_hz: 10\nwait_for_daemon_s: 30\n"
    if i == 0:
        head += ("aircraft:\n  - id: h60\n    type: UH-60A\n    keyframes:\n"
                 "      - {t: 0, position: [0, 0, %g]}\n" % HUB_Z)
        lines.append("      - {object_id: s00_sling, shape: CABLE, dimensions: [0.0127, 0, 3.048],"
                     " mass_kg: 2, cable_segments: 20, attached_to: h60}")
    elif i < N_CABLES:
        # Lying: the cable's axis (body -z) turned horizontal, along the bearing.
        b = 2 * math.pi * i / N_CABLES
        w1, z1 = math.cos(b / 2), math.sin(b / 2)
        c = math.cos(math.pi / 4)
        lines.append("      - {object_id: s%02d_cable, shape: CABLE, dimensions: [0.0127, 0, 3.048],"
                     " mass_kg: 2, cable_segments: 20, initial_position: [%.3f, %.3f, 0.01],"
                     " initial_orientation: [%.6f, %.6f, %.6f, %.6f]}"
                     % (i, 12 * math.cos(b), 12 * math.sin(b), w1 * c, w1 * c, z1 * c, c * z1))
    return head + """personnel:
  - {person_id: s%02d_person, position: [%.3f, %.3f, 0], heading_rad: 0}
steps:
  - wait: {topic: server_status, total: 1, timeout_s: 60}
  - objects:
%s
  - flow_query: {query_id: s%02d_query, points: [%s]}
  - object: {object_id: s%02d_bad, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: -1,
             initial_position: [0, -40, 0.25]}
  - wait: {event_key: s%02d_bad, timeout_s: 60}
  - wait: {topic: flow_result, key: s%02d_query, count: 1, timeout_s: 60}
  - log: "ready"
  - wait: {topic: object_pose, key: go, count: 1, timeout_s: 300}
  - log: "window"
  - wait: {seconds: %g, timeout_s: %g}
  - log: "end"
""" % (i, px, py, "\n".join(lines), i, pts, i, i, i, WINDOW_S, WINDOW_S + 60)


# The start signal: once every station is ready, the driver starts station
# "go", whose one object's first pose starts every station's window.
GO_SCRIPT = """
wait_for_daemon_s: 30
steps:
  - object: {object_id: go, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 200,
             initial_position: [0, 45, 0.25]}
  - wait: {seconds: %g, timeout_s: %g}
  - end: {dispose: false}
""" % (WINDOW_S + 5, WINDOW_S + 60)


# -- the daemon and its memory ------------------------------------------------
config = h.daemon_config(clock="realtime", grid_hz=1, wake_hz=0, status_hz=1,
                         extra="limits:\n  max_personnel: %d\n" % max(64, N_STATIONS))
daemon = h.start_daemon(config)
rss = []  # (wall s, VmRSS kB)
cpu = []  # (wall s, daemon CPU s, [CPU s of each station process])
stop_sampling = threading.Event()
CLK_TCK = os.sysconf("SC_CLK_TCK")


def cpu_seconds(pid):
    """utime + stime of process pid (s), None once it has gone."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / CLK_TCK
    except (OSError, IndexError, ValueError):
        return None


def sample_rss():
    while not stop_sampling.is_set():
        try:
            with open("/proc/%d/status" % daemon.pid) as f:
                for line in f:
                    if line.startswith("VmRSS:"):
                        rss.append((time.time(), int(line.split()[1])))
        except OSError:
            pass
        cpu.append((time.time(), cpu_seconds(daemon.pid), [cpu_seconds(p.pid) for p in procs]))
        stop_sampling.wait(1.0)


procs = []  # The station processes (sample_rss reads their CPU time).
sampler = threading.Thread(target=sample_rss, daemon=True)
sampler.start()

skip = "wake_geometry,hazard_grid"
if COUNT_ONLY:
    skip += ",object_pose,personnel_hazard,flow_result,cable_state"
names = ["s%02d" % i for i in range(N_STATIONS)]


def station_filters(n):
    """--filter flags of station n (RW_SOAK_FILTER=1): its own objects and
    cable (ids "n_..."), the start signal, its own person and query."""
    if not FILTERED:
        return []
    return ["--filter", "object_pose=object_id LIKE '%s_%%' OR object_id = 'go'" % n,
            "--filter", "cable_state=object_id LIKE '%s_%%'" % n,
            "--filter", "personnel_hazard=person_id = '%s_person'" % n,
            "--filter", "flow_result=query_id = '%s_query'" % n]


procs.extend(h.start_station(n, station_script(i),
                             extra=["--skip", skip, "--view", "none"] + station_filters(n))
             for i, n in enumerate(names))


def logged(n, what):
    try:
        with open(h.path(n, "station.jsonl")) as f:
            return any(json.loads(line)["what"] == what for line in f if line.strip())
    except (OSError, ValueError):
        return False


deadline = time.monotonic() + 240
while time.monotonic() < deadline and not all(logged(n, "log ready") for n in names):
    if any(p.poll() is not None for p in procs):
        break
    time.sleep(0.5)
h.log("%d of %d stations ready" % (sum(logged(n, "log ready") for n in names), N_STATIONS))
go = h.start_station("go", GO_SCRIPT, extra=["--skip", "wake_geometry,hazard_grid,object_pose,"
                                                      "personnel_hazard,flow_result,cable_state",
                                                      "--view", "none"])
rcs = [h.wait(p, WINDOW_S + 120) for p in procs]
h.wait(go, 60)
stop_sampling.set()
h.stop(daemon, timeout=10)
for n, rc in zip(names, rcs):
    h.check(rc == 0, "station %s ran its script (exit %s): %s" % (n, rc, h.tail(n + ".err", 3).strip()))


# -- the common window ----------------------------------------------------------
def step_wall(n, what):
    return next((s["wall"] for s in h.read(n, "station") if s["what"] == what), None)


ready = [step_wall(n, "log ready") for n in names]
start = [step_wall(n, "log window") for n in names]
end = [step_wall(n, "log end") for n in names]
if None in ready or None in start or None in end:
    h.fail("a station never got ready, never saw the start or never reached its end")
    h.finish()
w0, w1 = max(start), min(end)
h.check(w1 - w0 >= 0.8 * WINDOW_S, "common window of all %d stations: %.1f s (all ready %.1f s "
        "after the first)" % (N_STATIONS, w1 - w0, max(ready) - min(ready)))

# Every box, the cable and the start signal "go" have poses.
n_objects = N_STATIONS * BOXES_PER_STATION + N_CABLES + 1
status = [s for s in h.read("s00", "server_status") if w0 <= s["wall"] <= w1]
h.check(len(status) >= 2, "%d ServerStatus samples in the window" % len(status))
if len(status) < 2:
    h.finish()
f0, f1 = status[0]["frame"], status[-1]["frame"]
frames = f1 - f0
rate = frames / (status[-1]["wall"] - status[0]["wall"])
overruns = status[-1]["overruns"] - status[0]["overruns"]
h.check(all(s["object_count"] == n_objects for s in status),
        "ServerStatus.object_count is %d (every good object, no bad one) all window (%s)"
        % (n_objects, sorted(set(s["object_count"] for s in status))))


# -- nothing lost ------------------------------------------------------------------
def frames_of(n, topic, key_field, want_key=None):
    """{key: set of frames} of station n's topic in frames f0..f1."""
    out = {}
    for s in h.read(n, topic):
        if f0 <= s["frame"] <= f1 and (want_key is None or s[key_field] == want_key):
            out.setdefault(s[key_field], set()).add(s["frame"])
    return out


# -- frame rate: held or DEGRADED ----------------------------------------------------
held = overruns <= 0.001 * frames and abs(rate / BLADE_PASSAGE_HZ - 1) < 0.01
degraded_everywhere = all(
    any(s["state"] == "DEGRADED" for s in h.read(n, "server_status")) and
    any("DEGRADED" in e["message"] for e in h.read(n, "event")) for n in names)
h.check(held or degraded_everywhere,
        "frame rate %.3f Hz (blade passage %.3f), %d overruns in %d frames: %s"
        % (rate, BLADE_PASSAGE_HZ, overruns, frames,
           "held" if held else "DEGRADED, reported to every station" if degraded_everywhere
           else "neither held nor reported DEGRADED"))

# -- nothing lost ------------------------------------------------------------------
# ObjectPose, CableState and PersonnelHazard are KEEP_LAST 1 (ICD): the
# daemon's asynchronous writer sends the latest sample of an instance, so
# when a frame's sample is still unsent as the next frame writes its own
# (the sending thread starved, which is what a DEGRADED daemon on an
# overloaded machine is) the older one is replaced, never sent; a station
# starved as long has its reader's sample replaced the same way. In a frame
# rate that held, every frame must arrive; DEGRADED, at least
# KEEP_LAST_1_MIN of the (instance, frame) pairs: the 85 % for
# best-effort poses on a lossy link (measured here: 89 to 100 % per station
# and topic). FlowResult (KEEP_LAST 16, reliable) and the events
# (KEEP_LAST 100) must lose nothing either way.
KEEP_LAST_1_MIN = 1.0 if held else 0.85
want = set(range(f0, f1 + 1))
gaps = {}  # (topic, key, frame) -> stations that miss it
fractions = []
for i, n in enumerate(names):
    summary = json.load(open(h.path(n, "summary.json")))
    counts = summary.get("received", summary)
    events = h.read(n, "event")
    h.check(any(e["key"] == "%s_bad" % n and e["severity"] == "WARNING" for e in events),
            "%s got the WARNING event naming its bad object" % n)
    # What station i subscribed to: every object, cable, person and query,
    # or (filtered) its own boxes, its cable if it has one and "go", its own
    # person and query.
    has_cable = 1 if i < N_CABLES else 0
    seen_objects = BOXES_PER_STATION + has_cable + 1 if FILTERED else n_objects
    seen_cables = has_cable if FILTERED else N_CABLES
    seen_people = 1 if FILTERED else N_STATIONS
    if COUNT_ONLY:
        # Lower bounds: the station ran longer than the window, so what it
        # missed in the window shows as a count below them.
        for topic, per_frame, need in (("object_pose", seen_objects, KEEP_LAST_1_MIN),
                                       ("flow_result", seen_people, 1.0),
                                       ("personnel_hazard", seen_people, KEEP_LAST_1_MIN)):
            got = counts.get(topic, 0)
            h.check(got >= need * per_frame * (frames + 1), "%s: %d %s >= %.2f x %d x %d frames"
                    % (n, got, topic, need, per_frame, frames + 1))
        continue
    per_frame = [("object_pose", frames_of(n, "object_pose", "object_id"), seen_objects),
                 ("cable_state", frames_of(n, "cable_state", "object_id"), seen_cables),
                 ("personnel_hazard", frames_of(n, "personnel_hazard", "person_id", "%s_person" % n), 1)]
    for topic, got, n_keys in per_frame:
        if n_keys == 0:
            h.check(not got, "%s: no %s (it subscribed to none): got %d instances" % (n, topic, len(got)))
            continue
        pairs = n_keys * len(want)
        have = sum(len(f & want) for f in got.values())
        for k, f in got.items():
            for x in want - f:
                gaps.setdefault((topic, k, x), []).append(n)
        fractions.append(have / pairs)
        h.check(len(got) == n_keys and have >= KEEP_LAST_1_MIN * pairs,
                "%s: %s of %d instances (want %d) in frames %d..%d: %d of %d (%.2f %%, need %.0f %%)"
                % (n, topic, len(got), n_keys, f0, f1, have, pairs, 100.0 * have / pairs,
                   100 * KEEP_LAST_1_MIN))
    flow = frames_of(n, "flow_result", "query_id", "%s_query" % n).get("%s_query" % n, set())
    h.check(not (want - flow), "%s: its own FlowResult in every frame (%d missing)" % (n, len(want - flow)))
if gaps:
    everywhere = sum(1 for v in gaps.values() if len(v) == N_STATIONS)
    h.log("keep-last-1 gaps: %d (topic, instance, frame) missing, %d of them at every station "
          "(never sent by the daemon); frames %s" % (len(gaps), everywhere,
                                                     sorted(set(k[2] for k in gaps))[:10]))

# -- memory --------------------------------------------------------------------------
judged = [kb for t, kb in rss if w0 + WARMUP_S <= t <= w1]
growth = None
if len(judged) >= 2:
    growth = (max(judged) - judged[0]) / judged[0]
    h.check(growth < RSS_GROWTH, "daemon VmRSS %.1f -> max %.1f MB after %.0f s warm-up: %+.2f %% (bound %.0f %%)"
            % (judged[0] / 1024, max(judged) / 1024, WARMUP_S, 100 * growth, 100 * RSS_GROWTH))
else:
    h.fail("too few VmRSS samples after the warm-up (%d)" % len(judged))

print("\nsoak summary")
print("  %-28s %s" % ("stations", N_STATIONS))
print("  %-28s %d boxes + %d cables, %d persons, %d queries x %d points"
      % ("inputs", N_STATIONS * BOXES_PER_STATION, N_CABLES, N_STATIONS, N_STATIONS, QUERY_POINTS))
print("  %-28s %.1f s, frames %d..%d (%d)" % ("window", w1 - w0, f0, f1, frames))
print("  %-28s %.3f Hz (blade passage %.3f)" % ("frame rate", rate, BLADE_PASSAGE_HZ))
print("  %-28s %d (%.3f %% of frames)" % ("overruns in window", overruns, 100.0 * overruns / max(frames, 1)))
print("  %-28s %s" % ("state in window", sorted(set(s["state"] for s in status))))
print("  %-28s p99 %.2f at the end" % ("realtime fraction", status[-1]["realtime_fraction_p99"]))
if rss:
    print("  %-28s start %.1f MB, after warm-up %.1f MB, max %.1f MB, growth %s"
          % ("daemon VmRSS", rss[0][1] / 1024, judged[0] / 1024 if judged else 0,
             max(kb for _, kb in rss) / 1024, "%+.2f %%" % (100 * growth) if growth is not None else "?"))
if fractions:
    print("  %-28s %.2f %% (worst station and topic)" % ("keep-last-1 frames received", 100 * min(fractions)))
in_window = [c for c in cpu if w0 <= c[0] <= w1 and c[1] is not None and None not in c[2]]
if len(in_window) >= 2:
    (ta, da, sa), (tb, db, sb) = in_window[0], in_window[-1]
    per_station = [(b - a) / (tb - ta) for a, b in zip(sa, sb)]
    print("  %-28s mean %.3f, max %.3f CPU s/s per station (sum %.2f); daemon %.2f CPU s/s"
          % ("CPU in window", sum(per_station) / len(per_station), max(per_station),
             sum(per_station), (db - da) / (tb - ta)))
print("  %-28s %s" % ("mode", ("counts only" if COUNT_ONLY else "every frame checked") +
                      (", filtered to each station's own" if FILTERED else "")))
h.finish()

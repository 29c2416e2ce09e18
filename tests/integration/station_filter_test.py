"""rotorwash-station --filter: a ContentFilteredTopic (Fast DDS's SQL
filter). Real processes, driven clock in lockstep, loopback profile:

- station "s03" writes its two boxes and reads object_pose through
  `object_id LIKE 's03_%' OR object_id = 'go'`; station "drv" flies the
  UH-60A, writes N_OTHER boxes of other stations and the box "go", and reads
  only "go"'s pose (its lockstep runs on it). s03 must get a pose of each of
  its boxes and of "go" in every frame of the window in which it had all
  three, and no pose of any other object, while ServerStatus shows that the
  daemon serves them all. (With writer-side filtering on the daemon's
  best-effort pose writer, Fast DDS 2.9.1 sent s03 almost none of its poses:
  rw/server/icd_topics.cc, kDaemonReaderFilters.)
- a malformed expression, an unknown field, a topic the station does not
  read, a flag without "=" and two filters of one topic each exit 2 with a
  message naming the problem.
"""
import math

from station_harness import Harness, hover_script_head

h = Harness()
profile = h.profile

N_OTHER = 48
SIM_S = 4.0  # 69 frames at the UH-60A's 17.19 Hz blade passage.
S03_POSES = 50  # s03 ends after this many poses of "go".
FILTER = "object_pose=object_id LIKE 's03_%' OR object_id = 'go'"

# -- bad command lines (no daemon needed) ----------------------------------------
quiet = "steps:\n  - wait: {seconds: 0.1, timeout_s: 5}\n"
for name, flags, want in (
        ("bad_expr", ["object_pose=object_id LIKE"], "Fast DDS's SQL filter refused"),
        ("bad_field", ["object_pose=no_such_field = 'x'"], "Fast DDS's SQL filter refused"),
        ("bad_topic", ["no_such_topic=object_id = 'x'"], "is not a topic this station reads"),
        ("bad_form", ["object_id = 'x'"], "is not a topic this station reads"),
        ("no_eq", ["object_pose"], "--filter needs TOPIC=EXPRESSION"),
        ("twice", ["object_pose=frame > 1", "object_pose=frame < 9"], "is given twice")):
    extra = [a for f in flags for a in ("--filter", f)] + ["--view", "none"]
    flag = " ".join(flags)
    rc = h.station(name, quiet, extra=extra, timeout=30, want_rc=None)
    err = h.tail(name + ".err", 40)
    h.check(rc == 2 and want in err, "--filter \"%s\" exits 2 (got %s) saying \"%s\": %s"
            % (flag, rc, want, err.strip().splitlines()[0] if err.strip() else "(no message)"))

# -- the daemon, the filtered station and the driver ------------------------------
own_lines = "\n".join(
    "      - {object_id: s03_box%d, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 200,"
    " initial_position: [%.3f, 30, 0.25]}" % (k, -2.0 + 4.0 * k) for k in range(2))
other_lines = []
for i in range(N_OTHER):
    a = 2 * math.pi * i / N_OTHER
    other_lines.append("      - {object_id: s%02d_box%d, shape: BOX, dimensions: [0.5, 0.5, 0.5],"
                       " mass_kg: 200, initial_position: [%.3f, %.3f, 0.25]}"
                       % ((0, 1, 2, 4, 5, 6)[i % 6], i // 6, 40 * math.cos(a), 40 * math.sin(a)))
other_lines.append("      - {object_id: go, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 200,"
                   " initial_position: [0, 45, 0.25]}")
S03_SCRIPT = """clock: realtime
rate_hz: 10
wait_for_daemon_s: 30
steps:
  - objects:
%s
  - wait: {topic: object_pose, key: go, count: %d, timeout_s: 90}
""" % (own_lines, S03_POSES)
DRV_SCRIPT = hover_script_head() + """steps:
  - objects:
%s
  - advance: %g
""" % ("\n".join(other_lines), SIM_S)

daemon = h.start_daemon(h.daemon_config(clock="driven", grid_hz=0.05, status_hz=1), profile=profile)
s03 = h.start_station("s03", S03_SCRIPT, extra=["--filter", FILTER, "--view", "none"],
                      profile=profile)
h.wait_for_step("s03", "publish rotorwash/object_spec s03_box1", timeout=60)

drv = h.start_station("drv", DRV_SCRIPT, extra=["--filter", "object_pose=object_id = 'go'",
                                                "--skip", "wake_geometry,hazard_grid", "--view", "none"],
                      profile=profile)
rc_drv = h.wait(drv, 120)
rc_s03 = h.wait(s03, 60)
h.stop(daemon)
h.check(rc_drv == 0, "driver ran its script (exit %s): %s" % (rc_drv, h.tail("drv.err", 5).strip()))
h.check(rc_s03 == 0, "s03 ran its script (exit %s): %s" % (rc_s03, h.tail("s03.err", 5).strip()))

# -- what s03 received ------------------------------------------------------------
poses = h.read("s03", "object_pose")
frames, walls = {}, {}
for s in poses:
    frames.setdefault(s["object_id"], set()).add(s["frame"])
    walls.setdefault(s["object_id"], []).append((s["wall"], s["frame"]))
mine = {"s03_box0", "s03_box1", "go"}
h.check(set(frames) == mine, "s03 received poses of exactly %s (got %s)"
        % (sorted(mine), sorted(frames)[:8]))
counts = [s["object_count"] for s in h.read("s03", "server_status")]
h.check(counts and max(counts) == N_OTHER + 3,
        "the daemon served all %d objects meanwhile (ServerStatus.object_count %s)"
        % (N_OTHER + 3, sorted(set(counts))))
if set(frames) >= mine:
    f0 = max(min(frames[k]) for k in mine)
    f1 = min(max(frames[k]) for k in mine)
    gaps = {k: sorted(set(range(f0, f1 + 1)) - frames[k])[:5] for k in mine}
    # s03 had all three from about its first frames and ended after
    # S03_POSES of "go" (10 frames allowed for its two boxes to start).
    h.check(f1 - f0 + 1 >= S03_POSES - 10 and not any(gaps.values()),
            "each of s03's objects and go a pose every frame %d..%d (gaps %s)" % (f0, f1, gaps))

h.finish()

"""rotorwashd end to end with several stations, driven clock paced by the wall
clock (sim time = wall time, so the daemon's wall-clock silence timer and its
sim-time hold and fade line up):

- objects published before the daemon started are picked up (transient
  local): station "early" writes them, then the daemon starts;
- a silent aircraft publisher gives the deadline WARNING event naming it and
  the fade-out (its wake shrinks, then the aircraft count drops);
- SIGHUP applies new hazard thresholds: later grids carry them, and their
  indices agree with them;
- a station that joins late gets the ServerStatus at once, the recent events
  (the silence warning of before it joined) and the next grids.
"""
from station_harness import Harness

h = Harness()

HUB_Z = 4.572
HOLD_S, FADE_S = 1.0, 2.0
NEW_THRESHOLDS = [10.0, 20.0, 30.0]

config = h.daemon_config(clock="driven", grid_hz=2, wake_hz=4, status_hz=4, extra="""\
aircraft:
  timeout_s: 0.25
  hold_s: %g
  fade_out_s: %g
""" % (HOLD_S, FADE_S))
h.write("daemon_hup.yaml", config + "hazard:\n  thresholds_n: %s\n" % NEW_THRESHOLDS)

early = h.start_station("early", """
wait_for_daemon_s: 0
steps:
  - objects:
      - {object_id: e1, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 50, initial_position: [25, 0, 0.375]}
      - {object_id: e2, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 50, initial_position: [0, 25, 0.375]}
  - log: "objects written"
  - wait: {status: STOPPING, timeout_s: 90}
""", extra=["--skip", "wake_geometry,hazard_grid"])
h.wait_for_step("early", "objects written")
daemon = h.start_daemon(config)

crew_script = """
clock: driven
rate_hz: 20
wait_for_daemon_s: 15
aircraft:
  - id: h1
    type: UH-60A
    keyframes:
      - {t: 0, position: [0, 0, %g]}
  - id: h2
    type: UH-60A
    keyframes:
      - {t: 0, position: [100, 100, %g]}
steps:
  - wait: {status: RUNNING, timeout_s: 15}
  # A standing query 4 m under h2's disk: its downwash shows h2's wake fade.
  - flow_query: {query_id: under_h2, points: [[104, 100, 2]]}
  - advance: 2
  - silence: h2
  - wait: {event_key: h2, timeout_s: 3, advance: true}
  - log: "late joiner now"
  - advance: %g
  - log: "SIGHUP"
  - command: "cp daemon_hup.yaml daemon.yaml && kill -HUP $(cat daemon.pid)"
  - advance: 3
""" % (HUB_Z, HUB_Z, HOLD_S + FADE_S + 1.0)
crew = h.start_station("crew", crew_script)

late = None
if h.wait_for_step("crew", "late joiner now", timeout=60):
    late = h.start_station("late", """
wait_for_daemon_s: 0
steps:
  - wait: {topic: server_status, total: 1, timeout_s: 5}
  - log: "status"
  - wait: {topic: hazard_grid, count: 2, timeout_s: 10}
""")
rc = h.wait(crew, 90)
h.check(rc == 0, "crew station ran its script (exit %s): %s" % (rc, h.tail("crew.err", 5).strip()))
if late:
    h.check(h.wait(late, 20) == 0, "late station got status and grids: %s" % h.tail("late.err", 3).strip())
h.stop(daemon)
h.wait(early, 10)

# -- transient local --------------------------------------------------------
poses = h.read("crew", "object_pose")
for oid in ("e1", "e2"):
    h.check(sum(1 for s in poses if s["object_id"] == oid) > 50,
            "%s, written before the daemon started, gets poses" % oid)

# -- silent aircraft --------------------------------------------------------
steps = h.read("crew", "station")
silence = next((s for s in steps if s["what"] == "silence h2"), None)
events = h.read("crew", "event")
warn = [e for e in events if e["key"] == "h2" and e["severity"] == "WARNING"]
h.check(len(warn) >= 1, "a WARNING event names the silent aircraft h2 (%s)" % [e["message"] for e in warn])
if warn and silence:
    delay = warn[0]["wall"] - silence["wall"]
    h.check(0.2 <= delay <= 1.0, "it came %.2f s after h2 fell silent (deadline 0.25 s)" % delay)
status = h.read("crew", "server_status")
if silence:
    before = [s for s in status if s["wall"] < silence["wall"]]
    after = [s for s in status if s["wall"] > silence["wall"] + HOLD_S + FADE_S + 0.5]
    during = [s for s in status if silence["wall"] + HOLD_S + 0.3 < s["wall"] < silence["wall"] + HOLD_S + FADE_S]
    h.check(before and before[-1]["aircraft_count"] == 2, "two aircraft before the silence (%s)"
            % [s["aircraft_count"] for s in before[-1:]])
    h.check(after and after[-1]["aircraft_count"] == 1, "one aircraft after hold and fade-out (%s)"
            % [s["aircraft_count"] for s in after[-1:]])
    # The fade, seen in the flow under h2: its downwash holds while h2 is
    # held, falls over fade_out_s, and is gone after the fade.
    flow = [(r["wall"] - silence["wall"], -r["velocities"][0][2])
            for r in h.read("crew", "flow_result") if r["query_id"] == "under_h2"]
    t_fade = 0.25 + HOLD_S
    held = [w for t, w in flow if 0 < t < t_fade - 0.1]
    fading = [w for t, w in flow if t_fade + 0.3 < t < t_fade + FADE_S - 0.3]
    gone = [w for t, w in flow if t > t_fade + FADE_S + 0.5]
    h.check(held and fading and gone, "flow under h2 while held, fading and after (%d, %d, %d results)"
            % (len(held), len(fading), len(gone)))
    if held and fading and gone:
        h.check(held[-1] > 2.0, "downwash under h2 while it is held: %.2f m/s" % held[-1])
        h.check(fading[-1] < 0.8 * held[-1] and min(fading) < max(fading),
                "it falls during the fade-out (%.2f -> %.2f m/s)" % (fading[0], fading[-1]))
        h.check(abs(gone[-1]) < 0.1 * held[-1], "and is gone after it (%.3f m/s)" % gone[-1])

# -- SIGHUP -----------------------------------------------------------------
hup = next((s for s in steps if s["what"].startswith("command")), None)
grids = h.read("crew", "hazard_grid")
if hup:
    old = [g for g in grids if g["wall"] < hup["wall"]]
    new = [g for g in grids if g["wall"] > hup["wall"] + 1.0]
    h.check(old and all(abs(a - b) < 1e-3 for a, b in zip(old[-1]["thresholds_n"], [67, 133, 267])),
            "grids before SIGHUP: the shipped thresholds (%s)" % (old[-1]["thresholds_n"] if old else None))
    h.check(new and all(abs(a - b) < 1e-3 for a, b in zip(new[-1]["thresholds_n"], NEW_THRESHOLDS)),
            "grids after SIGHUP: the new thresholds (%s)" % (new[-1]["thresholds_n"] if new else None))
    if new:
        g = new[-1]
        bad = sum(1 for f, i in zip(g["force_n"], g["index"])
                  if i != sum(1 for t in g["thresholds_n"] if f >= t)
                  and all(abs(f - t) > 1e-3 * t for t in g["thresholds_n"]))
        h.check(bad == 0, "new grid indices agree with the new thresholds (%d cells do not)" % bad)

# -- late joiner ------------------------------------------------------------
if late:
    lstatus = h.read("late", "server_status")
    h.check(lstatus and lstatus[0]["rt"] < 3.0,
            "late joiner got ServerStatus %.2f s after it started" % (lstatus[0]["rt"] if lstatus else -1))
    levents = h.read("late", "event")
    h.check(any(e["key"] == "h2" and e["severity"] == "WARNING" for e in levents),
            "late joiner got the recent events (the silence warning of before it joined)")
    h.check(len(h.read("late", "hazard_grid")) >= 2, "late joiner got the next grids")
h.finish()

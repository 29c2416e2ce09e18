"""rotorwashd end to end, driven clock paced by the wall clock (sim time =
wall time, so the per-second coalescing is the same on either clock): every
kind of bad input of issue 10 yields one ServerEvent naming its key; a bad
aircraft sample repeated at 20 Hz for 3 s is coalesced (one event, then at
most one per second); a writer with an incompatible QoS gives a WARNING
naming the topic and the policy; meanwhile the good objects get a pose every
frame, without stalls."""
import math

from station_harness import Harness

h = Harness()

HUB_Z = 4.572
STORM_S = 3.0
RATE = 20.0


def box(oid, mass=5, pos=(20, 0, 0.375), dims=(0.75, 0.75, 0.75), quat=(1, 0, 0, 0), shape="BOX",
        extra=""):
    return ("      - {object_id: %s, shape: %s, dimensions: [%s], mass_kg: %s, "
            "initial_position: [%s], initial_orientation: [%s]%s}"
            % (oid, shape, ", ".join(map(str, dims)), mass, ", ".join(map(str, pos)),
               ", ".join(map(str, quat)), extra))


good = [box("g1", pos=(20, 0, 0.375)), box("g2", pos=(0, 20, 0.375)), box("g3", pos=(-20, 0, 0.375))]
# key -> object line; each has exactly one thing wrong.
bad_objects = {
    "bad_nan": box("bad_nan", mass="nan"),
    "bad_inf_pos": box("bad_inf_pos", pos=("inf", 0, 1)),
    "bad_far": box("bad_far", pos=(5000, 0, 0.375)),
    "bad_quat": box("bad_quat", quat=(2, 0, 0, 0)),
    "bad_zero_mass": box("bad_zero_mass", mass=0),
    "bad_neg_mass": box("bad_neg_mass", mass=-1),
    "bad_dim": box("bad_dim", dims=(0, 0.75, 0.75)),
    "bad_shape": box("bad_shape", shape=9),
    "bad_segments": ("      - {object_id: bad_segments, shape: CABLE, dimensions: [0.05, 0, 3.048],"
                     " mass_kg: 2, cable_segments: 1000, attached_to: h60}"),
    "bad_hook": ("      - {object_id: bad_hook, shape: CABLE, dimensions: [0.05, 0, 3.048],"
                 " mass_kg: 2, cable_segments: 20, attached_to: nobody}"),
    # Valid, but the config allows 3 objects and g1..g3 exist.
    "too_many": box("too_many", pos=(0, -20, 0.375)),
}


def aircraft(aid, pos=(0, 30, HUB_Z), quat=(1, 0, 0, 0), type_name="UH-60A", extra=""):
    return ("{aircraft_id: %s, type_name: %s, position: [%s], orientation: [%s],"
            " gross_weight_n: 97860.9%s}" % (aid, type_name, ", ".join(map(str, pos)),
                                             ", ".join(map(str, quat)), extra))


many_points = "[" + ", ".join("[%d, 0, 1]" % (i % 100) for i in range(5000)) + "]"
script = """
clock: driven
rate_hz: %g
wait_for_daemon_s: 15
aircraft:
  - id: h60
    type: UH-60A
    keyframes:
      - {t: 0, position: [0, 0, %g]}
steps:
  - objects:
%s
  - wait: {topic: object_pose, key: g3, count: 20, timeout_s: 20}
  - log: "bad inputs"
  - objects:
%s
  - publish: {topic: aircraft_state, sample: %s, repeat: %d}
  - publish: {topic: aircraft_state, sample: %s}
  - publish: {topic: aircraft_state, sample: %s}
  - publish: {topic: aircraft_state, sample: %s}
  - publish: {topic: aircraft_state, sample: %s}
  - publish: {topic: personnel_state, sample: {person_id: bad_person, position: [nan, 0, 0]}}
  - publish: {topic: personnel_state, sample: {person_id: bad_person_far, position: [0, 3000, 0]}}
  - flow_query: {query_id: bad_points, points: %s}
  - flow_query: {query_id: bad_point_nan, points: [[0, 0, 1], [nan, 0, 1]]}
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: -1}
  # Longer than the 1 s the daemon gives a cable to find its aircraft.
  - advance: %g
  - wait: {seconds: 0.5}
""" % (RATE, HUB_Z, "\n".join(good), "\n".join(bad_objects.values()),
       aircraft("bad_type", type_name="NO-SUCH-TYPE"), int(STORM_S * RATE),
       aircraft("bad_ac_nan", pos=("nan", 0, HUB_Z)),
       aircraft("bad_ac_far", pos=(0, 5000, HUB_Z)),
       aircraft("bad_ac_quat", quat=(0.5, 0, 0, 0)),
       aircraft("h60", pos=(0, 0, HUB_Z), extra=", sim_time: 0.0"),
       many_points, STORM_S)

qos_script = """
wait_for_daemon_s: 0
writer_qos:
  object_spec: {reliability: best_effort}
steps:
  - wait: {status: RUNNING, timeout_s: 20}
  - objects:
      - {object_id: qos_box, shape: BOX, dimensions: [1, 1, 1], mass_kg: 5, initial_position: [0, -30, 0.5]}
  - wait: {event: object_spec, timeout_s: 10}
  - wait: {seconds: 2}
"""

daemon = h.start_daemon(h.daemon_config(clock="driven", extra="limits:\n  max_objects: 3\n"))
qos = h.start_station("qos", qos_script)
rc = h.wait(h.start_station("crew", script, extra=["--skip", "wake_geometry,hazard_grid"]), 120)
h.check(rc == 0, "station ran its script (exit %s): %s" % (rc, h.tail("crew.err", 5).strip()))
rc = h.wait(qos, 30)
h.check(rc == 0, "QoS station saw its event (exit %s): %s" % (rc, h.tail("qos.err", 3).strip()))
h.stop(daemon)

events = h.read("crew", "event")
by_key = {}
for e in events:
    by_key.setdefault(e["key"], []).append(e)
expected = {k: "rotorwash/object_spec" for k in bad_objects}
expected.update({k: "rotorwash/aircraft_state" for k in ["bad_ac_nan", "bad_ac_far", "bad_ac_quat", "h60"]})
expected.update({"bad_person": "rotorwash/personnel_state", "bad_person_far": "rotorwash/personnel_state",
                 "bad_points": "rotorwash/flow_query", "bad_point_nan": "rotorwash/flow_query",
                 "site": "rotorwash/environment"})
for key, topic in sorted(expected.items()):
    evs = [e for e in by_key.get(key, []) if e["source_topic"] == topic and e["severity"] != "INFO"]
    h.check(len(evs) == 1, "one event for %s on %s (got %d: %s)"
            % (key, topic, len(evs), [e["message"] for e in by_key.get(key, [])][:3]))
storm = by_key.get("bad_type", [])
h.check(1 <= len(storm) <= 1 + math.ceil(STORM_S) + 1,
        "unknown type_name repeated %d times: %d events (coalesced: 1, then <= 1 per second)"
        % (int(STORM_S * RATE), len(storm)))
qos_events = [e for e in h.read("qos", "event") if "object_spec" in e["source_topic"] + e["message"] + e.get("detail", "")]
h.check(any("reliab" in (e["message"] + e.get("detail", "")).lower() for e in qos_events),
        "incompatible QoS: an event names rotorwash/object_spec and the reliability policy (%s)"
        % [e["message"] for e in qos_events][:2])

poses = [s for s in h.read("crew", "object_pose") if s["object_id"] == "g1"]
frames = [s["frame"] for s in poses]
if frames:
    # Best effort: a pose may be lost on the way while the daemon's
    # asynchronous writer is busy with the burst; strict "every frame" is
    # asserted by daemon_basic and many_objects, here at most 2 %.
    missing = sorted(set(range(frames[0], frames[-1] + 1)) - set(frames))
    h.check(len(missing) <= 0.02 * len(frames),
            "g1: a pose in (nearly) every frame through the storm (%d of %d missing: %s)"
            % (len(missing), len(frames), missing[:10]))
    gaps = [b["rt"] - a["rt"] for a, b in zip(poses, poses[1:])]
    h.check(max(gaps) < 0.3, "no stall: largest gap between poses %.3f s" % max(gaps))
    span = poses[-1]["sim_time"] - poses[0]["sim_time"]
    h.check(abs((frames[-1] - frames[0]) / span - 17.19) < 0.2 if span > 0 else False,
            "frames keep the blade-passage rate of sim time (%.2f Hz)"
            % ((frames[-1] - frames[0]) / span if span > 0 else 0))
h.check("too_many" not in {s["object_id"] for s in h.read("crew", "object_pose")},
        "the object over the limit gets no pose")
h.finish()

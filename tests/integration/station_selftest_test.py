"""rotorwash-station against itself (no daemon): a recorder station
(--record-inputs) reads what a player station writes, which proves the
plumbing the daemon tests rely on: the ICD QoS match between writers and
readers, driven-clock sim_time stamps, keyframe interpolation, raw bad values
(NaN, negative mass, unknown type) going on the wire unchanged, flow-query
point order, repeats, and disposes. Also: a bad script exits 2 naming the
line and the key."""
import math

from station_harness import Harness

h = Harness()

RATE = 20.0
player = """
clock: driven
rate_hz: %g
wait_for_daemon_s: 10
aircraft:
  - id: h1
    type: UH-60A
    interpolation: linear
    keyframes:
      - {t: 0, position: [0, 0, 4.572]}
      - {t: 1, position: [2, 0, 4.572]}
steps:
  - objects:
      - {object_id: box1, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 5,
         initial_position: [12, 0, 0.375]}
      - {object_id: bad, shape: BOX, dimensions: [1, 1, 1], mass_kg: -1,
         initial_position: [nan, 0, 0]}
      - {object_id: sling, shape: CABLE, dimensions: [0.05, 0, 3.048], mass_kg: 2,
         attached_to: h1}
  - publish:
      topic: aircraft_state
      sample: {aircraft_id: h2, type_name: NO-SUCH-TYPE, position: [0, 0, 1], gross_weight_n: 1}
      repeat: 5
  - flow_query: {query_id: q1, points: [[1, 2, 3], [4, 5, 6], [7, 8, 9]]}
  - advance: 2
  - dispose: {topic: object_spec, key: box1}
  - wait: {seconds: 0.5}
""" % RATE

recorder = """
wait_for_daemon_s: 0
steps:
  - wait: {topic: aircraft_state, key: h1, total: 35, timeout_s: 30}
  - wait: {topic: object_spec, total: 3, timeout_s: 10}
  - wait: {seconds: 1.5}
"""

# Bad scripts: exit 2, the message names the line and the key.
BAD_SCRIPTS = [
    ("steps:\n  - advance: 1\n  - wait: {topic: object_pose, count: x}\n",
     ":3:", "steps[1].wait.count: must be an integer"),
    ("rate_hz: 30\nlockstp: true\n", ":2:", "lockstp: unknown key"),
    ("aircraft:\n  - id: a\n    type: UH-60A\n    keyframes:\n      - {t: 1, position: [0, 0, 5]}\n"
     "      - {t: 1, position: [1, 0, 5]}\n", ":6:", "keyframes[1].t: keyframe times must increase"),
    ("aircraft:\n  - id: a\n    type: NOPE\n    keyframes: [{t: 0, position: [0, 0, 5]}]\n",
     ":2:", "aircraft[0].weight_n: required"),
    ("steps:\n  - objects:\n      - {object_id: b, shape: BOX, dimensions: [1, 1], mass_kg: 1,"
     " initial_position: [0, 0, 0]}\n", ":3:", "steps[0].objects[0].dimensions: must be a list of 3 numbers"),
    ("steps:\n  - objects:\n      - {object_id: %s, shape: BOX, dimensions: [1, 1, 1], mass_kg: 1,"
     " initial_position: [0, 0, 0]}\n" % ("x" * 65), ":3:", "object_id: is 65 characters"),
    ("steps:\n  - jump: 3\n", ":2:", "steps[0].jump: unknown step"),
    ("steps:\n  - silence: ghost\n", ":2:", "is not an aircraft of this script"),
    ("steps:\n  - publish: {topic: object_pose, sample: {}}\n", ":2:", "must be an input topic"),
    ("clock: realtime\nlockstep: true\n", ":2:", "lockstep: needs clock: driven"),
    ("steps: [\n", ":", "not valid YAML"),
]
import subprocess, os
station = os.path.join(h.bin_dir, "rotorwash-station")
for i, (text, line, what) in enumerate(BAD_SCRIPTS):
    path = h.write("bad%d.yaml" % i, text)
    r = subprocess.run([station, "check", path], capture_output=True, text=True, env=h.env)
    h.check(r.returncode == 2 and (path + line) in r.stderr and what in r.stderr,
            "bad script %d exits 2 naming %s%s and \"%s\": %s" % (i, os.path.basename(path), line, what,
                                                              r.stderr.strip()))
r = subprocess.run([station, "run", path, "--domain", "999"], capture_output=True, text=True, env=h.env)
h.check(r.returncode == 2, "bad command line exits 2 (%s)" % r.stderr.strip().splitlines()[0])

# Every shipped station script parses.
scenarios = os.path.join(h.source_dir, "config", "scenarios")
for name in sorted(os.listdir(scenarios)):
    if name.startswith("station_") and name.endswith(".yaml"):
        r = subprocess.run([station, "check", os.path.join(scenarios, name)], capture_output=True,
                           text=True, env=h.env)
        h.check(r.returncode == 0, "shipped script %s parses: %s" % (name, (r.stdout + r.stderr).strip()))

rec = h.start_station("recorder", recorder, extra=["--record-inputs"])
h.station("player", player, timeout=60)
h.check(h.wait(rec, 30) == 0, "recorder station ran to its end")

states = [s for s in h.read("recorder", "aircraft_state") if s["aircraft_id"] == "h1"]
h.check(len(states) >= 35, "recorder got %d AircraftState samples of h1 (>= 35 of 41 best effort)" % len(states))
times = [s["sim_time"] for s in states]
h.check(all(b >= a for a, b in zip(times, times[1:])), "sim_time never goes backwards")
h.check(all(abs(t * RATE - round(t * RATE)) < 1e-9 for t in times), "sim_time is k / rate_hz exactly")
h.check(max(times) >= 2.0 - 1e-9, "last tick at sim_time 2.0 (got %g)" % max(times))
for s in states:
    t = s["sim_time"]
    want_x = 2 * min(t, 1.0)
    want_vx = 2.0 if t < 1.0 else 0.0
    if abs(s["position"][0] - want_x) > 1e-9 or abs(s["velocity"][0] - want_vx) > 1e-9:
        h.fail("h1 at %g s: x %g vx %g, want %g %g" % (t, s["position"][0], s["velocity"][0], want_x, want_vx))
        break
h.check(all(abs(s["gross_weight_n"] - 97860.9) < 1e-6 for s in states),
        "default weight from the catalog (97860.9 N)")

h2 = [s for s in h.read("recorder", "aircraft_state") if s["aircraft_id"] == "h2"]
h.check(3 <= len(h2) <= 5 and all(s["type_name"] == "NO-SUCH-TYPE" for s in h2),
        "raw aircraft sample repeated (got %d of 5, best effort)" % len(h2))

specs = {s["object_id"]: s for s in h.read("recorder", "object_spec")}
h.check(set(specs) == {"box1", "bad", "sling"}, "all three ObjectSpecs arrived: %s" % sorted(specs))
if "bad" in specs:
    h.check(specs["bad"]["mass_kg"] == -1 and math.isnan(specs["bad"]["initial_position"][0]),
            "negative mass and NaN go on the wire unchanged")
if "sling" in specs:
    h.check(specs["sling"]["shape"] == "CABLE" and specs["sling"]["cable_segments"] == 20 and
            specs["sling"]["attached_to"] == "h1", "cable defaults: 20 segments, attached_to h1")
disposed = [s for s in h.read("recorder", "object_spec", alive_only=False) if s["sample"] == "disposed"]
h.check(any(s["object_id"] == "box1" for s in disposed), "dispose of box1 recorded with its key")

queries = h.read("recorder", "flow_query")
h.check(len(queries) == 1 and queries[0]["points"] == [[1, 2, 3], [4, 5, 6], [7, 8, 9]],
        "flow query points in script order")

h.finish()

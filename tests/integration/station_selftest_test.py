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

# A bad script: exit 2, the message names the line and the key.
bad = h.write("bad.yaml", "steps:\n  - advance: 1\n  - wait: {topic: object_pose, count: x}\n")
import subprocess, os
r = subprocess.run([os.path.join(h.bin_dir, "rotorwash-station"), "check", bad],
                   capture_output=True, text=True, env=h.env)
h.check(r.returncode == 2, "bad script exits 2 (got %d)" % r.returncode)
h.check(":3:" in r.stderr and "steps[1].wait.count" in r.stderr,
        "bad script message names line 3 and steps[1].wait.count: %s" % r.stderr.strip())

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

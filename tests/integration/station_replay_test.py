"""rotorwash-station --record FILE.sqlite, replay and watch (issue 12).

A driven-clock run in lockstep (a UH-60A hovering at 15 ft, a 0.2 kg and a
600 kg box, a slung cable, a person, a standing flow query) is recorded to
SQLite with the station's own inputs, on the daemon's domain. The recording
is checked against itself: one row per received sample, counts equal to the
summary in meta, valid JSON bodies with the typed columns filled, the
player's steps, the views. Then `replay` publishes its outputs on a second
domain with no daemon, where `watch` records them again: every output topic
arrives with the same instances, states and CDR bytes, in the same order, so
the poses are reproduced bit for bit (the recorder/replayer round trip).
`watch` publishes nothing: no input sample is recorded on that domain.
The domain ids are the test's (A) and the test's + 1 (B)."""
import json

from station_harness import Harness, hover_script_head

h = Harness()
domain_b = h.domain + 1

script = hover_script_head() + """\
personnel:
  - {person_id: marshal, position: [0, 20, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  # A flow query is volatile: sent once the daemon reads (its first status).
  - wait: {status: RUNNING, timeout_s: 15}
  - flow_query: {query_id: profile, points: [[12.27, 0, 0.5], [12.27, 0, 1.0]]}
  - advance: 1
  - objects:
      - {object_id: box_light, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 0.2,
         initial_position: [12.27, 0, 0.375]}
      - {object_id: box_heavy, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 600,
         initial_position: [-12.27, 0, 0.375]}
      - {object_id: sling, shape: CABLE, dimensions: [0.0127, 0, 3.048], mass_kg: 2,
         cable_segments: 10, attached_to: h60}
  - advance: 2.5
  - log: "replay source done"
"""

OUTPUTS = ["object_pose", "cable_state", "hazard_grid", "personnel_hazard", "flow_result",
           "server_status", "event"]
INPUTS = ["aircraft_state", "object_spec", "environment", "personnel_state", "flow_query"]

a = h.path("a.sqlite")
daemon = h.start_daemon(h.daemon_config(clock="driven", grid_hz=2))
rc = h.wait(h.start_station("crew", script, record=a,
                            extra=["--record-inputs", "--skip", "wake_geometry"]), 120)
h.check(rc == 0, "station ran its script (exit %s): %s" % (rc, h.tail("crew.err", 5).strip()))
h.stop(daemon)

meta = dict(h.sql(a, "SELECT key, value FROM meta"))
h.check(meta.get("format") == "rotorwash-station recording" and meta.get("version") == "1",
        "meta names the format and version (%s %s)" % (meta.get("format"), meta.get("version")))
h.check(meta.get("exit_code") == "0", "meta: exit code 0 (%s)" % meta.get("exit_code"))
received = json.loads(meta.get("received", "{}"))
for topic in OUTPUTS + INPUTS:
    n = h.sql(a, "SELECT COUNT(*) FROM samples WHERE topic = ? AND state = 'alive'", (topic,))[0][0]
    # Every alive sample counted by the station is one row (and only those).
    h.check(n == received.get(topic, 0) and (n > 0 or topic == "event"),
            "%s: %d rows = %d received" % (topic, n, received.get(topic, 0)))
h.check(h.sql(a, "SELECT COUNT(*) FROM samples WHERE topic = 'wake_geometry'")[0][0] == 0,
        "--skip wake_geometry: no rows")
bad = h.sql(a, "SELECT COUNT(*) FROM samples WHERE NOT json_valid(body) OR cdr IS NULL")[0][0]
h.check(bad == 0, "every body is valid JSON for SQLite and every row has its CDR bytes (%d bad)" % bad)
untyped = h.sql(a, "SELECT COUNT(*) FROM samples WHERE topic IN ('object_pose', 'cable_state', "
                   "'flow_result') AND state = 'alive' AND (sim_time IS NULL OR frame IS NULL)")[0][0]
h.check(untyped == 0, "per-frame outputs carry sim_time and frame columns (%d without)" % untyped)
# The columns are the body's fields (the view reads them from the JSON).
mismatch = h.sql(a, "SELECT COUNT(*) FROM object_pose WHERE state = 'alive' AND "
                    "(frame != json_extract((SELECT body FROM samples s WHERE s.seq = object_pose.seq), "
                    "'$.frame') OR z IS NULL)")[0][0]
h.check(mismatch == 0, "object_pose view: frame and z from the body (%d mismatches)" % mismatch)
light_top = h.sql(a, "SELECT MAX(z) FROM object_pose WHERE object_id = 'box_light'")[0][0]
h.check(light_top is not None and light_top > 0.375, "the 0.2 kg box moved (highest z %s m)" % light_top)
disposed = h.sql(a, "SELECT COUNT(*) FROM samples WHERE topic = 'object_spec' AND state = 'disposed'")[0][0]
h.check(disposed == 3, "the station's own disposes of its 3 objects are recorded (%d)" % disposed)
steps = [r[0] for r in h.sql(a, "SELECT what FROM steps ORDER BY seq")]
h.check("log replay source done" in steps and steps[-1] == "done", "steps: the player's log (%d rows)" % len(steps))

# Replay on domain B (no daemon there) into a watching station.
b = h.path("b.sqlite")
watch = h.start_tool("watch", ["watch", "--record", b, "--domain", str(domain_b),
                               "--dds-profile", h.profile])
rc = h.wait(h.start_tool("replay", ["replay", a, "--domain", str(domain_b), "--dds-profile",
                                    h.profile, "--rate", "2", "--wait-for-readers", "15"]), 120)
h.check(rc == 0, "replay exit 0 (%s): %s" % (rc, h.tail("replay.err", 5).strip()))
rc = h.stop(watch)
h.check(rc == 0, "watch stops on SIGTERM with exit 0 (%s)" % rc)
h.check(dict(h.sql(b, "SELECT key, value FROM meta")).get("command") == "watch", "b.sqlite: meta command watch")


def rows(path, topic):
    return h.sql(path, "SELECT key, state, cdr FROM samples WHERE topic = ? ORDER BY seq", (topic,))


for topic in OUTPUTS:
    ra, rb = rows(a, topic), rows(b, topic)
    # Exact: the same instances, states and bytes, in the same order.
    same = ra == rb
    first = next((i for i, (x, y) in enumerate(zip(ra, rb)) if x != y), min(len(ra), len(rb)))
    h.check(same, "%s: replayed and recorded again, %d of %d samples identical%s" %
            (topic, len(rb), len(ra), "" if same else " (first difference at %d)" % first))
poses_a = h.sql(a, "SELECT body FROM samples WHERE topic = 'object_pose' ORDER BY seq")
poses_b = h.sql(b, "SELECT body FROM samples WHERE topic = 'object_pose' ORDER BY seq")
h.check(poses_a == poses_b and len(poses_a) > 50,
        "the poses' JSON (17 significant digits) is identical too (%d poses)" % len(poses_a))
for topic in INPUTS:
    n = h.sql(b, "SELECT COUNT(*) FROM samples WHERE topic = ?", (topic,))[0][0]
    h.check(n == 0, "domain B: no %s (replay publishes outputs, watch publishes nothing): %d" % (topic, n))

# Bad command lines exit 2 with a message.
for i, (args, what) in enumerate([(["replay"], "no recording"),
                   (["replay", h.path("missing.sqlite")], "a missing file"),
                   (["replay", h.write("not.sqlite", "not a database\n")], "not SQLite"),
                   (["replay", a, "--rate", "-1"], "a negative rate"),
                   (["watch", "--duration", "0"], "a zero duration")]):
    rc = h.wait(h.start_tool("bad%d" % i, args), 20)
    err = h.tail("bad%d.err" % i, 3).strip()
    h.check(rc == 2 and err != "", "%s: exit 2 with a message (%s: %s)" % (what, rc, err.splitlines()[0] if err else ""))
h.finish()

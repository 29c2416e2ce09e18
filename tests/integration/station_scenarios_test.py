"""The shipped scenarios (config/scenarios/, issue 12): every station script
there passes `rotorwash-station check`, and runs in driven clock against its
own fresh rotorwashd, cut short with --max-sim-time (3.5 s: past the time
every scenario has placed its objects), recorded to SQLite with its inputs.
Each must exit 0, reach the cut (a daemon output at sim time >= 3 s), get a
pose for every object it placed and draw no WARNING or ERROR event about an
input or object from the daemon (a shipped scenario sends nothing the daemon
rejects and throws no body past the speed guard). The object
lists for rotorwash-sim (a YAML sequence at the top) are not station scripts
and are left out. A realtime-clock script (demo_uh60_hover.yaml) drives the
driven daemon at the wall clock's pace. Every scenario runs on the test's domain, one after the
other (each daemon is stopped before the next starts)."""
import glob
import os

from station_harness import Harness

h = Harness()
CUT_S = 3.5

scenarios = []
for path in sorted(glob.glob(os.path.join(h.source_dir, "config", "scenarios", "*.yaml"))):
    with open(path) as f:
        body = [l for l in f if l.strip() and not l.lstrip().startswith("#")]
    if body and body[0].startswith("- "):
        continue  # an object list for rotorwash-sim
    scenarios.append(path)
names = [os.path.basename(p) for p in scenarios]
for want in ["h60_boxes_mass_sweep.yaml", "h60_lpd_crosswind.yaml", "h60_cable.yaml",
             "h60_hazard_curtain.yaml", "xv15_hover.yaml", "ch53e_hover.yaml", "vertrep_two_seats.yaml"]:
    h.check(want in names, "config/scenarios/%s is shipped" % want)

for path in scenarios:
    name = os.path.splitext(os.path.basename(path))[0]
    rc = h.wait(h.start_tool("check_" + name, ["check", path]), 20)
    h.check(rc == 0, "%s: check exit 0 (%s): %s" % (name, rc, h.tail("check_%s.err" % name, 2).strip()))
    daemon = h.start_daemon(h.daemon_config(clock="driven", grid_hz=1), name="daemon_" + name)
    rec = h.path(name + ".sqlite")
    rc = h.wait(h.start_tool(name, ["run", path, "--record", rec, "--record-inputs",
                                    "--skip", "wake_geometry", "--max-sim-time", str(CUT_S),
                                    "--domain", str(h.domain), "--dds-profile", h.profile]), 120)
    h.stop(daemon)
    if not h.check(rc == 0, "%s: ran to the cut, exit 0 (%s): %s" % (name, rc, h.tail(name + ".err", 3).strip())):
        continue
    last = h.sql(rec, "SELECT MAX(sim_time) FROM samples WHERE topic IN ('object_pose', "
                      "'personnel_hazard', 'flow_result', 'cable_state')")[0][0]
    h.check(last is not None and last >= CUT_S - 0.5, "%s: daemon outputs up to sim time %s s" % (name, last))
    placed = {r[0] for r in h.sql(rec, "SELECT key FROM samples WHERE topic = 'object_spec' AND state = 'alive'")}
    posed = {r[0] for r in h.sql(rec, "SELECT key FROM samples WHERE topic = 'object_pose' AND state = 'alive'")}
    h.check(placed <= posed, "%s: a pose for each of the %d objects placed (missing: %s)" %
            (name, len(placed), sorted(placed - posed)))
    # Events about inputs and objects name their source topic; the daemon's
    # own (a driven-clock frame over its period: DEGRADED) name none. An
    # aircraft's silence timer runs on the wall clock (0.25 s), which a
    # loaded machine can stall the station for: not a fault of the scenario.
    bad = h.sql(rec, "SELECT message FROM event WHERE severity IN ('WARNING', 'ERROR') AND "
                     "source_topic != '' AND message NOT LIKE 'no state for %'")
    h.check(not bad, "%s: no WARNING or ERROR event about an input or object (%s)" %
            (name, "; ".join(r[0] for r in bad[:3])))
h.finish()

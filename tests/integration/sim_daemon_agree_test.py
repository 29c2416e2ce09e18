"""rotorwash-sim and rotorwashd (driven clock) on the same inputs give the same
poses, bit for bit (issue 10, "On the site pipeline").

Both build their site from one rotorwashd config by the same BuildSiteConfig
(rotorwash-sim --site-config): the same catalog, physics and hazard files,
hazard grid (20 x 20 m here, refreshed in slices at 2 Hz, so the batch holds
grid points too), served region (the grid: the same wake length), field
accuracy, frame step and frame period. The inputs are made identical:
- the aircraft hovers (velocities 0), so the daemon's extrapolation of its
  latest state to the frame time gives the position and attitude it was
  sent, whatever the station's tick times; its weight is the catalog's in
  both;
- the objects are present before the first frame in both: the station writes
  them while it holds tick 0 (the daemon's time origin), and no frame can
  run before the next tick; the daemon adds the objects that arrived between
  two frames in object_id order, as rotorwash-sim --site-config does (the
  slot order sets the order of the evaluation batch and of the ODE bodies,
  which changes the last bits);
- no environment sample (the daemon's defaults are the config's: no wind,
  the physics config's air density and deck), no personnel, no queries.
What is inherent and avoided here: objects placed after the first frame
enter the daemon at the frame after they arrive (wall-clock timing), and a
moving aircraft is extrapolated from the station's tick times, which
rotorwash-sim does not model.

Every ObjectPose received (position, orientation, velocity, at_rest,
sim_time) and every CableState node must equal rotorwash-sim's row of that
frame exactly (both written with 17 significant digits, which read back to
the same double). ObjectPose and CableState are best effort, keep last 1 on
both sides: a frame's sample is replaced by the next frame's if that comes
before the first was sent or taken (the daemon may run two frames back to
back in lockstep, and the station's recorder formats the 21 nodes of a
CableState while the next one arrives), so the test asks for at least 80 %
of the frames of each object and of the cable (measured: every pose, and 58
to 67 of 67 CableStates on a loaded 2-core machine) and for the last frame's
poses; it compares everything received. The objects
must move (the light box and the ball are thrown, the 3 kg box is blown
along the ground), so the comparison is not of objects at rest.
"""
import csv
import math
import os
import subprocess

from station_harness import Harness, hover_script_head

h = Harness()

HUB_Z = 4.572            # 15 ft.
HOOK_Z = HUB_Z - 2.6     # config/aircraft/UH-60A.yaml hook_offset_m.
RUN_S = 4.0              # Driven frames after the objects are in (about 69).
OBJECTS = [  # Not in object_id order: both sides add them in that order.
    "{object_id: light, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 0.2,"
    " initial_position: [8, 0, 0.375]}",
    "{object_id: few_kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 3,"
    " initial_position: [0, 8, 0.375]}",
    "{object_id: ball, shape: SPHERE, dimensions: [0.4, 0.4, 0.4], mass_kg: 0.5,"
    " initial_position: [-7, -3, 0.2]}",
    "{object_id: heavy, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 600,"
    " initial_position: [-8, 0, 0.375]}",
    "{object_id: sling, shape: CABLE, dimensions: [0.0127, 0, 3.048], mass_kg: 2,"
    " cable_segments: 20, attached_to: h60, initial_position: [0, 0, %g]}" % HOOK_Z,
]
IDS = ["light", "few_kg", "ball", "heavy", "sling"]

config_dir = os.path.join(h.source_dir, "config")
hazard = h.write("hazard_20m.yaml", """\
grid:
  centre_m: [0.0, 0.0]
  extent_x_m: 20.0
  extent_y_m: 20.0
  cell_size_m: 1.0
""")
config_text = """\
site:
  id: site
  hazard_grid: true
frame:
  clock: driven
output:
  hazard_grid_hz: 2
  wake_geometry_hz: 0
  status_hz: 1
files:
  hazard_config: %s
  physics_config: %s/physics.yaml
  aircraft_dir: %s/aircraft
""" % (hazard, config_dir, config_dir)

script = hover_script_head(HUB_Z) + """steps:
  - objects:
%s
  # Hold tick 0 (re-sent at rate_hz, so the aircraft is not silent): no
  # frame can run until the next tick, and the specs arrive meanwhile.
  - wait: {seconds: 1.5, advance: false, timeout_s: 5}
  - advance: %g
  - end: {dispose: false}
""" % ("\n".join("      - " + o for o in OBJECTS), RUN_S)

daemon = h.start_daemon(config_text)
rc = h.wait(h.start_station("crew", script, extra=["--skip", "wake_geometry,hazard_grid"]), 120)
h.check(rc == 0, "station ran its script (exit %s): %s" % (rc, h.tail("crew.err", 5).strip()))
h.stop(daemon)

# -- the offline simulator on the daemon's config -----------------------------
objects_yaml = h.write("objects.yaml", "".join("- %s\n" % o for o in OBJECTS))
sim = subprocess.run([os.path.join(h.bin_dir, "rotorwash-sim"), "--site-config", h.path("daemon.yaml"),
                      "--aircraft", "UH-60A", "--aircraft-id", "h60", "--hub", "0,0,%g" % HUB_Z,
                      "--objects", objects_yaml, "--duration", str(RUN_S), "--warmup", "0",
                      "--out", h.path("sim")],
                     capture_output=True, text=True, env=h.env)
h.check(sim.returncode == 0, "rotorwash-sim --site-config ran (%s)" % sim.stderr.strip()[-300:])

# A flag the site config decides is refused, naming both (exit 2).
clash = subprocess.run([os.path.join(h.bin_dir, "rotorwash-sim"), "--site-config", h.path("daemon.yaml"),
                        "--aircraft", "UH-60A", "--hub", "0,0,%g" % HUB_Z, "--objects", objects_yaml,
                        "--duration", "1", "--out", h.path("clash"), "--physics",
                        os.path.join(config_dir, "physics.yaml")],
                       capture_output=True, text=True, env=h.env)
h.check(clash.returncode == 2 and "--physics cannot be combined with --site-config" in clash.stderr,
        "--site-config with --physics exits 2 naming both (exit %d: %s)"
        % (clash.returncode, clash.stderr.strip()[-200:]))


def read_csv(name):
    try:
        with open(h.path("sim", name)) as f:
            return list(csv.DictReader(f))
    except OSError:
        return []


sim_poses = {(int(r["frame"]), r["object_id"]): r for r in read_csv("poses.csv")}
sim_nodes = {}
for r in read_csv("cables.csv"):
    sim_nodes.setdefault((int(r["frame"]), r["object_id"]), []).append(
        [float(r["x"]), float(r["y"]), float(r["z"])])
sim_frames = max([f for f, _ in sim_poses] or [0])
h.check(sim_frames >= 60, "rotorwash-sim stepped %d frames" % sim_frames)

# -- every pose of every frame received, exactly ------------------------------
poses = h.read("crew", "object_pose")
cables = h.read("crew", "cable_state")
daemon_frames = max([p["frame"] for p in poses] or [0])
last = min(daemon_frames, sim_frames)
h.check(last >= 60, "frames compared: 1..%d (daemon %d, sim %d)" % (last, daemon_frames, sim_frames))

compared, mismatches = 0, []
seen = {oid: set() for oid in IDS}
for p in poses:
    f, oid = p["frame"], p["object_id"]
    if f > last or oid not in seen:
        continue
    seen[oid].add(f)
    r = sim_poses.get((f, oid))
    if r is None:
        mismatches.append("%s frame %d: not in rotorwash-sim's poses.csv" % (oid, f))
        continue
    want = [float(r[k]) for k in ("sim_time", "x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz")]
    got = [p["sim_time"]] + p["position"] + p["orientation"] + p["velocity"]
    compared += 1
    if got != want or bool(int(r["at_rest"])) != p["at_rest"]:
        mismatches.append("%s frame %d: daemon %s at_rest %s, sim %s at_rest %s"
                          % (oid, f, got, p["at_rest"], want, r["at_rest"]))
h.check(compared > 0 and not mismatches,
        "%d poses equal bit for bit (%d differ; first: %s)" % (compared, len(mismatches), mismatches[:3]))
for oid in IDS:
    missing = sorted(set(range(1, last + 1)) - seen[oid])
    h.check(len(missing) <= 0.2 * last and last in seen[oid],
            "%s: poses of %d of frames 1..%d received, the last included (missing %s)"
            % (oid, len(seen[oid]), last, missing[:10]))

node_frames, node_mismatches = 0, []
for c in cables:
    f = c["frame"]
    if f > last:
        continue
    want = sim_nodes.get((f, c["object_id"]))
    node_frames += 1
    if want != c["nodes"]:
        node_mismatches.append("frame %d: %d daemon nodes, %s sim nodes, first daemon %s sim %s"
                               % (f, len(c["nodes"]), len(want) if want else 0, c["nodes"][:1],
                                  want[:1] if want else None))
h.check(node_frames >= 0.8 * last and not node_mismatches,
        "cable nodes of %d frames equal bit for bit (%d differ; first: %s)"
        % (node_frames, len(node_mismatches), node_mismatches[:2]))

# -- the comparison is of moving objects -------------------------------------
for oid, what in (("light", "thrown"), ("ball", "thrown"), ("few_kg", "blown along the ground")):
    r0, r1 = sim_poses.get((0, oid)), sim_poses.get((last, oid))
    if r0 and r1:
        moved = math.dist([float(r0[k]) for k in "xyz"], [float(r1[k]) for k in "xyz"])
        h.check(moved > 1.0, "%s is %s: moved %.2f m (> 1 m) by frame %d" % (oid, what, moved, last))
h.finish()

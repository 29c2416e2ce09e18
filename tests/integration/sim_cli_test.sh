#!/bin/sh
# Runs the real rotorwash-sim executable: every bad input (arguments, object
# file, physics config, hazard config) must exit with code 2 and a message
# naming what is wrong; a short good run must exit 0 and write poses.csv,
# cables.csv and, with --hazard, hazard.csv with one row per grid cell.
# Usage: sim_cli_test.sh PATH/TO/rotorwash-sim SOURCE_DIR WORK_DIR
set -u
tool=$1
src=$2
work=$3
rm -rf "$work"
mkdir -p "$work"
. "$(dirname "$0")/cli_common.sh"

cat > "$work/good.yaml" <<'YAML'
- object_id: crate
  shape: BOX
  dimensions: [0.6, 0.6, 0.6]
  mass_kg: 20
  initial_position: [6, 0, 0.3]
- object_id: sling
  shape: CABLE
  dimensions: [0.0127, 0, 3.048]
  mass_kg: 2
  cable_segments: 10
  attached_to: aircraft
YAML
cat > "$work/negative_mass.yaml" <<'YAML'
- object_id: crate
  shape: BOX
  dimensions: [0.6, 0.6, 0.6]
  mass_kg: -20
  initial_position: [6, 0, 0.3]
YAML
printf 'erp: 1.5\n' > "$work/bad_physics.yaml"
printf 'person: {mass_kg: .nan}\n' > "$work/bad_hazard.yaml"
printf 'ground: {deck_height_m: 2.0}\n' > "$work/deck2.yaml"
out="$work/out"
base="--aircraft UH-60A --hub 0,0,7.62 --duration 0.5 --warmup 1.5 --out $out"

expect_error "missing required flag --aircraft" --hub 0,0,7.62 --objects "$work/good.yaml" --duration 1 --out "$out"
expect_error "unknown aircraft type \"UH-99\"" --aircraft UH-99 --hub 0,0,7.62 \
  --objects "$work/good.yaml" --duration 1 --out "$out"
expect_error "--duration must be > 0 s (got -1)" --aircraft UH-60A --hub 0,0,7.62 \
  --objects "$work/good.yaml" --duration -1 --out "$out"
expect_error "--hub needs 3 comma-separated numbers X,Y,Z" --aircraft UH-60A --hub 0,7.62 \
  --objects "$work/good.yaml" --duration 1 --out "$out"
expect_error "crate" $base --objects "$work/negative_mass.yaml"
expect_error "mass_kg" $base --objects "$work/negative_mass.yaml"
expect_error "'erp' must be in [0, 1]" $base --objects "$work/good.yaml" --physics "$work/bad_physics.yaml"
expect_error "person.mass_kg: must be a finite number" $base --objects "$work/good.yaml" \
  --hazard "$work/bad_hazard.yaml"
expect_error "cannot open" $base --objects "$work/good.yaml" --physics "$work/missing.yaml"
expect_error "--azimuth-step-deg must be in (0, 90] deg" $base --objects "$work/good.yaml" \
  --azimuth-step-deg 0
expect_error "--release-steps-per-convection-step must be an integer in 0..64" $base --objects "$work/good.yaml" \
  --release-steps-per-convection-step 2.5
expect_error "--root-trailer must be an integer in 0..1" $base --objects "$work/good.yaml" --root-trailer yes
expect_error "--release-steps-per-convection-step is given twice" $base --objects "$work/good.yaml" \
  --release-steps-per-convection-step 5 --release-steps-per-convection-step 1
expect_error "--physics needs a non-empty value" $base --objects "$work/good.yaml" --physics ""
# The physics config's deck (2 m) applies unless --deck-height overrides it.
expect_error "hub must be above the deck" --aircraft UH-60A --hub 0,0,1.5 --duration 0.5 \
  --out "$out" --objects "$work/good.yaml" --physics "$work/deck2.yaml"

# A good run with the shipped configs and the hazard grid, the wake run as a
# real-time server would (one convection step per frame).
if ! "$tool" $base --objects "$work/good.yaml" --physics "$src/config/physics.yaml" \
    --hazard "$src/config/hazard.yaml" --release-steps-per-convection-step 5 > "$work/stdout" 2> "$work/stderr"; then
  fail "good run failed: $(cat "$work/stderr")"
else
  grep -qF "physics config $src/config/physics.yaml" "$work/stderr" ||
    fail "stderr does not name the physics config used"
  [ "$(head -1 "$out/poses.csv")" = "frame,sim_time,object_id,x,y,z,qw,qx,qy,qz,vx,vy,vz,at_rest" ] ||
    fail "poses.csv header: $(head -1 "$out/poses.csv")"
  # 0.5 s at 17.19 Hz = 9 frames after frame 0, one crate row each.
  rows=$(grep -c '^[0-9]*,[0-9.]*,crate,' "$out/poses.csv")
  [ "$rows" -eq 10 ] || fail "poses.csv has $rows crate rows (want 10)"
  # 11 nodes (10 links) per frame, 10 frames.
  nodes=$(grep -c ',sling,' "$out/cables.csv")
  [ "$nodes" -eq 110 ] || fail "cables.csv has $nodes sling rows (want 110)"
  [ "$(head -1 "$out/hazard.csv")" = "ix,iy,x,y,mean_force_n,max_force_n,max_index" ] ||
    fail "hazard.csv header: $(head -1 "$out/hazard.csv")"
  cells=$(($(wc -l < "$out/hazard.csv") - 1))
  [ "$cells" -eq 3600 ] || fail "hazard.csv has $cells cells (want 60 x 60)"
  # Physics, loosely: 1.5 s after start-up the downwash (2 v_h ~ 28 m/s at
  # the ground) has reached the ground under the rotor, so within 12 m of
  # the axis some cell feels more than the first threshold (67 N: ~14 m/s
  # over the whole person), while beyond 35 m, which the wall jet cannot
  # have reached yet, the force is under 5 N (the induced far field of a
  # vortex system of ~8 m radius, < 3 m/s there). max_index is 0..3 and never
  # below what the max force gives with the default thresholds.
  awk -F, 'NR > 1 {
      r = sqrt($3 * $3 + $4 * $4)
      if (r < 12 && $6 > near) near = $6
      if (r > 35 && $6 > far) far = $6
      want = ($6 >= 267) + ($6 >= 133) + ($6 >= 67)
      if ($7 < 0 || $7 > 3 || $7 < want) bad++
    }
    END {
      if (!(near > 67)) { print "near-rotor max force " near " N <= 67 N"; exit 1 }
      if (!(far < 5)) { print "far-field max force " far " N >= 5 N"; exit 1 }
      if (bad > 0) { print bad " cells with an index that disagrees with the force"; exit 1 }
    }' "$out/hazard.csv" || fail "hazard.csv physics"
fi

finish "rotorwash-sim command line"

#!/usr/bin/env bash
# The demo: installs the Debian packages, builds, starts rotorwashd with the
# shipped config (config/rotorwashd.yaml, real-time clock, loopback DDS),
# drives it in real time with rotorwash-station through
# config/scenarios/h60_lpd_crosswind.yaml (a UH-60A approaching, hovering 20 s
# at 15 ft over a deck with twelve boxes in an 18 kt wind from 45 deg
# starboard, departing), recorded to SQLite, stops the daemon with SIGTERM,
# prints what came back (the boxes' poses, the hazard grid, the personnel
# hazard, the server status and events) and draws the plots
# (rotorwash-station report). The recording, the plots and the logs stay in
# <build-dir>/demo/ (RW_DEMO_OUT overrides). Then, as a second example, the
# UH-60A 25 ft outwash profile from rotorwash-flow.
# Usage (as root, from anywhere): bash docker/demo.sh [build-dir]
# RW_DEMO_SKIP_OUTWASH=1 skips the second example.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-"$top/build"}
bash "$top/docker/install-deps.sh"
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$jobs" --target rotorwashd rotorwash-station rotorwash-flow
out=${RW_DEMO_OUT:-"$build/demo"}
mkdir -p "$out"   # the recording and the plots of an earlier run are replaced
daemon_pid=""
cleanup() {
  if [ -n "$daemon_pid" ] && kill -0 "$daemon_pid" 2>/dev/null; then kill -TERM "$daemon_pid"; fi
}
trap cleanup EXIT
# Loopback only (the network rule): the daemon and the station use this profile.
export RW_DDS_PROFILE="$top/config/dds/loopback.xml"
domain=42

echo "== rotorwashd: shipped config, domain $domain"
"$build/bin/rotorwashd" --config "$top/config/rotorwashd.yaml" --domain "$domain" \
  --dds-profile "$RW_DDS_PROFILE" > "$out/daemon.out" 2> "$out/daemon.err" &
daemon_pid=$!
echo "== rotorwash-station: config/scenarios/h60_lpd_crosswind.yaml (40 s in real time)"
"$build/bin/rotorwash-station" run "$top/config/scenarios/h60_lpd_crosswind.yaml" --realtime \
  --record "$out/recording.sqlite" --record-inputs --domain "$domain" --skip wake_geometry
echo "== SIGTERM to rotorwashd"
kill -TERM "$daemon_pid"
rc=0
wait "$daemon_pid" || rc=$?
daemon_pid=""
echo "rotorwashd exited with $rc"
tail -n 8 "$out/daemon.err" | sed 's/^/  daemon: /'
python3 "$top/docker/demo_summary.py" "$out/recording.sqlite"
echo
echo "== rotorwash-station report: plots"
"$build/bin/rotorwash-station" report "$out/recording.sqlite" --plots "$out/plots"

if [ "${RW_DEMO_SKIP_OUTWASH:-0}" != 1 ]; then
  echo
  echo "== second example: rotorwash-flow, UH-60A hub 7.62 m (25 ft), mean and peak over the last 10 s of 30 s"
  "$build/bin/rotorwash-flow" --aircraft UH-60A --hub 0,0,7.62 --duration 30 --average 10 \
    --points "$top/config/points/uh60a_outwash_profile.csv" --out "$out/outwash.csv" 2> "$out/flow.err"
  python3 - "$out/outwash.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
R = 8.18
print(f"{'r (m)':>7} {'r/R':>5} {'z (m)':>6} {'mean (m/s)':>11} {'peak (m/s)':>11} {'mean (kt)':>10}")
for r in rows:
    x, y, z = float(r['x']), float(r['y']), float(r['z'])
    if abs(y) > 1e-9 or x < 0:
        continue
    m, p = float(r['speed_mean']), float(r['speed_peak'])
    print(f"{x:7.1f} {x/R:5.2f} {z:6.2f} {m:11.2f} {p:11.2f} {m*1.943844:10.1f}")
PY
fi
echo
echo "== the recording, the plots and the logs are in $out"
echo "   (recording.sqlite: sqlite3 $out/recording.sqlite \"SELECT object_id, MAX(z) FROM object_pose GROUP BY object_id\")"

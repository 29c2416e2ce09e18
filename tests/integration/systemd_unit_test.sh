#!/bin/sh
# `cmake --install` into a DESTDIR stage, then `systemd-analyze verify` (and
# the offline security review) on the installed rotorwashd.service.
#
# Usage: systemd_unit_test.sh BUILD_DIR WORK_DIR PREFIX BINDIR CONFIG_DIR UNIT_DIR TOOLS
#   PREFIX, BINDIR, CONFIG_DIR: the configured install prefix, bin and config
#   directories (absolute); UNIT_DIR: the unit directory relative to PREFIX;
#   TOOLS: comma-separated executables that must be installed.
# Exit 0 pass, 1 fail, 77 skip (no systemd-analyze).
#
# verify checks that ExecStart's binary exists. The installed unit names the
# final path (e.g. /usr/bin/rotorwashd), which is inside the stage, not on
# this host; `systemd-analyze verify --root=` would need the whole of systemd's
# units inside the stage. So a copy of the installed unit whose ExecStart
# points into the stage is verified; everything else is byte for byte the
# installed unit. Until the rotorwashd target exists, a stub stands in for it.
set -u

build=$1 work=$2 prefix=$3 bindir=$4 confdir=$5 unitdir=$6 tools=$7
# The highest exposure score of `systemd-analyze security` accepted (0 best,
# 10 worst; the shipped unit scores 1.2): a hardening line lost fails the test.
max_exposure=2.0

fail() { echo "FAIL: $*" >&2; exit 1; }

if ! command -v systemd-analyze >/dev/null 2>&1; then
  echo "SKIP: systemd-analyze not found (Debian 12: package systemd)"
  exit 77
fi

rm -rf "$work"
mkdir -p "$work/stage" "$work/verify" || fail "cannot create $work"
stage=$work/stage

if ! DESTDIR=$stage cmake --install "$build" >"$work/install.log" 2>&1; then
  cat "$work/install.log" >&2
  fail "cmake --install failed (build every target first: cmake --build $build)"
fi

# FHS places.
unit=$stage$prefix/$unitdir/rotorwashd.service
[ -f "$unit" ] || fail "unit not installed at $prefix/$unitdir/rotorwashd.service"
for f in hazard.yaml physics.yaml aircraft/UH-60A.yaml dds/loopback.xml dds/loopback_udp.xml; do
  [ -f "$stage$confdir/$f" ] || fail "$confdir/$f not installed"
done
old_ifs=$IFS IFS=,
for t in $tools; do
  [ -x "$stage$bindir/$t" ] || fail "$bindir/$t not installed"
done
IFS=$old_ifs

# The unit names the installed paths.
grep -q "^ExecStart=$bindir/rotorwashd --config $confdir/rotorwashd.yaml --dds-profile $confdir/dds/loopback_udp.xml\$" "$unit" ||
  fail "ExecStart does not name $bindir/rotorwashd, $confdir/rotorwashd.yaml and $confdir/dds/loopback_udp.xml: $(grep '^ExecStart=' "$unit")"
grep -q "^Environment=RW_CONFIG_DIR=$confdir\$" "$unit" || fail "RW_CONFIG_DIR is not $confdir"
grep -q '^Type=notify$' "$unit" || fail "not Type=notify"
grep -q '^WatchdogSec=' "$unit" || fail "no WatchdogSec"
# The service's DDS profile must not carry shared memory (see the unit).
grep -q '<type>SHM</type>' "$stage$confdir/dds/loopback_udp.xml" && fail "loopback_udp.xml has an SHM transport"

if [ ! -x "$stage$bindir/rotorwashd" ]; then
  echo "note: rotorwashd is not built yet; verifying against a stub executable"
  mkdir -p "$stage$bindir"
  printf '#!/bin/sh\nexit 0\n' >"$stage$bindir/rotorwashd"
  chmod +x "$stage$bindir/rotorwashd"
fi
checked=$work/verify/rotorwashd.service
sed "s#^ExecStart=$bindir/#ExecStart=$stage$bindir/#" "$unit" >"$checked"

# verify exits 0 on warnings such as an unknown key: any output fails.
out=$(systemd-analyze verify "$checked" 2>&1)
rc=$?
if [ $rc -ne 0 ] || [ -n "$out" ]; then
  echo "$out" >&2
  fail "systemd-analyze verify (exit $rc) complained about the installed unit"
fi
echo "systemd-analyze verify: clean"

sec=$(systemd-analyze security --offline=yes "$checked" 2>&1)
level=$(echo "$sec" | sed -n 's/.*Overall exposure level for rotorwashd.service: \([0-9.]*\).*/\1/p')
if [ -z "$level" ]; then
  echo "note: no offline security review from this systemd-analyze; skipped it"
else
  echo "systemd-analyze security: exposure $level (accepted <= $max_exposure)"
  if ! awk -v l="$level" -v m="$max_exposure" 'BEGIN { exit !(l <= m) }'; then
    echo "$sec" >&2
    fail "exposure $level above $max_exposure"
  fi
fi
echo "PASS"

"""Helpers of the station integration tests: start the real rotorwashd and
rotorwash-station processes on one DDS domain over the loopback profile, wait
for them, read their recordings, and collect failures.

A test script is run by ctest as
    python3 TEST.py BIN_DIR SOURCE_DIR WORK_DIR DOMAIN_ID
and uses:
    h = Harness()                 # parses argv, cleans WORK_DIR
    d = h.start_daemon(config)    # rotorwashd --config ... --domain ...
    rc = h.station("name", script_text)        # runs to its end
    p = h.start_station("name", script_text)   # in the background
    poses = h.read("name", "object_pose")      # list of dicts
    h.check(cond, "message"); h.finish()
Every process gets RW_DDS_PROFILE=<source>/config/dds/loopback.xml (no
multicast, 127.0.0.1 only) and is killed at exit if still running.
"""
import atexit
import json
import os
import shutil
import signal
import sqlite3
import subprocess
import sys
import time


def hover_script_head(hub_z=4.572, clock="driven", rate_hz=20, lockstep=True):
    """Returns the head of a station script in which the UH-60A h60 hovers
    with its hub at hub_z (m) over the origin: clock, rate, lockstep, the
    wait for the daemon and the aircraft. The caller appends `steps:`."""
    return ("\nclock: %s\nrate_hz: %g\n%swait_for_daemon_s: 15\n"
            "aircraft:\n  - id: h60\n    type: UH-60A\n    keyframes:\n"
            "      - {t: 0, position: [0, 0, %g]}\n"
            % (clock, rate_hz, "lockstep: true\n" if lockstep else "", hub_z))


class Harness:
    def __init__(self):
        if len(sys.argv) != 5:
            sys.exit("usage: %s BIN_DIR SOURCE_DIR WORK_DIR DOMAIN_ID" % sys.argv[0])
        self.bin_dir, self.source_dir, self.work, domain = sys.argv[1:5]
        self.domain = int(domain)
        self.name = os.path.basename(sys.argv[0])
        shutil.rmtree(self.work, ignore_errors=True)
        os.makedirs(self.work)
        self.profile = os.path.join(self.source_dir, "config", "dds", "loopback.xml")
        self.env = dict(os.environ)
        self.env["RW_DDS_PROFILE"] = self.profile
        self.env["RW_CONFIG_DIR"] = os.path.join(self.source_dir, "config")
        self.failures = []
        self.procs = []
        self.t0 = time.monotonic()
        atexit.register(self._kill_all)

    # -- processes --------------------------------------------------------
    def path(self, *parts):
        return os.path.join(self.work, *parts)

    def log(self, msg):
        print("[%6.2f s] %s" % (time.monotonic() - self.t0, msg), flush=True)

    def _popen(self, name, argv, netns=None):
        """Starts argv (inside network namespace netns when given, through
        `ip netns exec`, which execs it: the pid is the program's)."""
        if netns is not None:
            argv = ["ip", "netns", "exec", netns] + list(argv)
        out = open(self.path(name + ".out"), "w")
        err = open(self.path(name + ".err"), "w")
        self.log("start %s: %s" % (name, " ".join(argv)))
        p = subprocess.Popen(argv, stdout=out, stderr=err, env=self.env, cwd=self.work)
        p.rw_name = name
        self.procs.append(p)
        return p

    def write(self, name, text):
        path = self.path(name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def daemon_config(self, clock="driven", grid_hz=2, wake_hz=0, status_hz=1, extra=""):
        """Returns a rotorwashd config (YAML text) for the tests: the shipped
        catalog, hazard and physics files by absolute path, the given clock and
        output rates, plus extra YAML sections appended verbatim."""
        config = os.path.join(self.source_dir, "config")
        return """\
site:
  id: site
server:
  id: rotorwashd
frame:
  clock: %s
output:
  hazard_grid_hz: %g
  wake_geometry_hz: %g
  status_hz: %g
files:
  hazard_config: %s/hazard.yaml
  physics_config: %s/physics.yaml
  aircraft_dir: %s/aircraft
%s""" % (clock, grid_hz, wake_hz, status_hz, config, config, config, extra)

    def start_daemon(self, config_text, name="daemon", extra=(), netns=None, profile=None):
        """Starts rotorwashd with the config (YAML text) on the test's domain;
        writes its pid to WORK/<name>.pid (scripts can `command: kill -HUP
        $(cat daemon.pid)`; stations run in WORK). netns, profile: run it in
        that network namespace, with that DDS profile (default loopback)."""
        config = self.write(name + ".yaml", config_text)
        argv = [os.path.join(self.bin_dir, "rotorwashd"), "--config", config,
                "--dds-profile", profile or self.profile,
                "--domain", str(self.domain)] + list(extra)
        p = self._popen(name, argv, netns)
        self.write(name + ".pid", "%d\n" % p.pid)
        return p

    def start_station(self, name, script_text, extra=(), record=None, domain=None,
                      netns=None, profile=None):
        """Starts rotorwash-station on the script (YAML text), recording to
        WORK/name/ (or to record, e.g. WORK/name.sqlite), on the test's domain
        (or domain); netns, profile as for start_daemon."""
        script = self.write(name + ".script.yaml", script_text)
        argv = [os.path.join(self.bin_dir, "rotorwash-station"), "run", script,
                "--record", record or self.path(name),
                "--domain", str(self.domain if domain is None else domain),
                "--dds-profile", profile or self.profile] + list(extra)
        return self._popen(name, argv, netns)

    def start_tool(self, name, args):
        """Starts rotorwash-station with args (e.g. ["watch", ...]) in the
        background; its output goes to WORK/name.out and .err."""
        return self._popen(name, [os.path.join(self.bin_dir, "rotorwash-station")] + list(args))

    def wait(self, p, timeout):
        """Waits for process p; returns its exit code (None if it timed out)."""
        try:
            rc = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.fail("%s did not exit within %.0f s" % (p.rw_name, timeout))
            p.kill()
            p.wait()
            return None
        self.log("%s exited %d" % (p.rw_name, rc))
        return rc

    def station(self, name, script_text, extra=(), timeout=60, want_rc=0, record=None):
        """Runs a station to its end; checks its exit code."""
        p = self.start_station(name, script_text, extra, record=record)
        rc = self.wait(p, timeout)
        if want_rc is not None and rc != want_rc:
            self.fail("%s exited %s (want %d): %s" % (name, rc, want_rc, self.tail(name + ".err")))
        return rc

    def wait_for_step(self, station, text, timeout=30):
        """Waits until station's WORK/<station>/station.jsonl logs a step whose
        text contains text (e.g. a `log:` line); returns its record or None."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            try:
                with open(self.path(station, "station.jsonl")) as f:
                    for line in f:
                        d = json.loads(line)
                        if text in d["what"]:
                            return d
            except (OSError, ValueError):
                pass
            time.sleep(0.05)
        self.fail("%s never logged \"%s\" within %.0f s" % (station, text, timeout))
        return None

    def stop(self, p, sig=signal.SIGTERM, timeout=5):
        """Sends sig to p and waits; returns its exit code (None on timeout)."""
        if p.poll() is None:
            p.send_signal(sig)
        return self.wait(p, timeout)

    def _kill_all(self):
        for p in self.procs:
            if p.poll() is None:
                p.kill()
                p.wait()

    def tail(self, name, n=20):
        try:
            with open(self.path(name)) as f:
                return "".join(f.readlines()[-n:])
        except OSError:
            return "(no %s)" % name

    # -- recordings -------------------------------------------------------
    def read(self, station, topic, alive_only=True):
        """Returns the recorded samples of topic (dicts), in receive order."""
        path = self.path(station, topic + ".jsonl")
        out = []
        try:
            with open(path) as f:
                for line in f:
                    if not line.endswith("\n"):
                        break  # The last line of a station killed while writing it.
                    line = line.strip()
                    if not line:
                        continue
                    d = json.loads(line)
                    if alive_only and d.get("sample", "alive") != "alive":
                        continue
                    out.append(d)
        except OSError:
            self.fail("no recording %s" % path)
        return out

    def sql(self, path, query, args=()):
        """Returns the rows of query on the SQLite recording at path."""
        con = sqlite3.connect("file:%s?mode=ro" % path, uri=True)
        try:
            return con.execute(query, args).fetchall()
        finally:
            con.close()

    # -- results ----------------------------------------------------------
    def check(self, cond, msg):
        if cond:
            self.log("ok: " + msg)
        else:
            self.fail(msg)
        return cond

    def fail(self, msg):
        self.log("FAIL: " + msg)
        self.failures.append(msg)

    # The first line of a report of each sanitizer (the sanitizer builds,
    # tests/run_sanitizers.sh): a child's report fails the test even where
    # the test does not look at that child's exit code (a process it kills).
    SANITIZER_REPORTS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer",
                         "runtime error: ", "WARNING: ThreadSanitizer")

    def check_sanitizer_reports(self):
        """Fails the test for each process whose stderr holds a sanitizer
        report (none outside the sanitizer builds)."""
        for name in sorted({p.rw_name for p in self.procs}):
            try:
                with open(self.path(name + ".err"), errors="replace") as f:
                    text = f.read()
            except OSError:
                continue
            for marker in self.SANITIZER_REPORTS:
                at = text.find(marker)
                if at >= 0:
                    line = text[text.rfind("\n", 0, at) + 1:].split("\n", 1)[0]
                    self.fail("%s: sanitizer report: %s" % (name, line))
                    break

    def finish(self):
        self._kill_all()
        self.check_sanitizer_reports()
        if self.failures:
            print("%s: %d failure(s):" % (self.name, len(self.failures)))
            for f in self.failures:
                print("  - " + f)
            for p in self.procs:
                print("---- %s stderr (tail) ----\n%s" % (p.rw_name, self.tail(p.rw_name + ".err")))
            sys.exit(1)
        print("%s: passed in %.1f s" % (self.name, time.monotonic() - self.t0))
        sys.exit(0)

"""DDS Security (issue 13): rotorwashd with authentication, access control and
encryption (config/dds/secure/, a PKI made now by make_pki.sh), and four
stations:
- an observer (read-only grant) records the daemon's ServerStatus throughout:
  it is let in and can read;
- a rogue (a station's subject on a certificate of another CA, with its own
  signed documents) hovers an aircraft: it never matches the daemon (its
  writers find no reader, so it gives up; it receives nothing), and the
  daemon counts no aircraft meanwhile;
- the observer identity trying to publish aircraft_state is refused (its
  station exits 1 naming the refusal) and the daemon counts no aircraft;
- an authorized station hovers a UH-60A over a box: the daemon counts its
  aircraft and serves the box's poses."""
import os
import signal
import subprocess
import time

from station_harness import Harness, hover_script_head

h = Harness()
pki = h.path("pki")
make = subprocess.run(["sh", os.path.join(h.source_dir, "config", "dds", "secure", "make_pki.sh"),
                       pki], capture_output=True, text=True)
if make.returncode != 0:
    h.fail("make_pki.sh failed: " + make.stderr)
    h.finish()


def security(identity):
    return os.path.join(pki, identity + ".security.yaml")


with open(security("daemon")) as f:
    daemon_security = f.read()
daemon = h.start_daemon(h.daemon_config(clock="driven", status_hz=10, extra=daemon_security))

# The observer: waits for the daemon's first ServerStatus (STARTING until an
# aircraft comes, in driven clock), then records until it is stopped.
observer = h.start_station("observer", """
wait_for_daemon_s: 0
steps:
  - wait: {topic: server_status, total: 1, timeout_s: 20}
  - log: "observer reads the daemon"
  - wait: {seconds: 100, timeout_s: 110}
""", extra=["--security", security("observer")])
h.wait_for_step("observer", "observer reads the daemon", timeout=25)

HOVER = hover_script_head(4.572).replace("wait_for_daemon_s: 15", "wait_for_daemon_s: %g")
BOX = ("  - objects:\n      - {object_id: box1, shape: BOX, dimensions: [0.75, 0.75, 0.75],"
       " mass_kg: 600, initial_position: [12.27, 0, 0.375]}\n")


def status_between(t0, t1):
    return [s for s in h.read("observer", "server_status") if t0 <= s["wall"] <= t1]


def wall_now():
    return time.time()


# The rogue: 4 s to find a reader of aircraft_state (an authorized station
# matches in well under 1 s on loopback).
t0 = wall_now()
rc = h.station("rogue", HOVER % 4 + "steps:\n" + BOX + "  - advance: 1\n", extra=[
    "--security", security("rogue")], timeout=30, want_rc=1)
t1 = wall_now()
h.check("no reader of rotorwash/aircraft_state matched" in h.tail("rogue.err", 5),
        "the rogue's writers never matched the daemon: %s" % h.tail("rogue.err", 1).strip())
rogue_got = {t: len(h.read("rogue", t)) for t in ("server_status", "event", "object_pose")}
h.check(sum(rogue_got.values()) == 0, "the rogue received nothing from the daemon (%s)" % rogue_got)
during = status_between(t0, t1)
# At 10 Hz the observer sees dozens of statuses in the rogue's 4 s.
h.check(len(during) >= 10, "the observer read %d ServerStatus while the rogue tried" % len(during))
h.check(all(s["aircraft_count"] == 0 for s in during),
        "the daemon counted no aircraft from the rogue (max %s)"
        % max([s["aircraft_count"] for s in during] or [None]))

# The observer identity publishing aircraft_state: refused when its writer
# is made, so the daemon never counts an aircraft from it.
t2 = wall_now()
rc = h.station("observer_pub", HOVER % 4 + "steps:\n  - advance: 1\n", extra=[
    "--security", security("observer")], timeout=30, want_rc=1)
h.check("DDS Security refused the writer of rotorwash/aircraft_state" in h.tail("observer_pub.err", 5),
        "the observer's aircraft_state writer was refused: %s"
        % h.tail("observer_pub.err", 1).strip())
time.sleep(1.0)  # Ten more statuses at 10 Hz.
t3 = wall_now()

# The authorized station: end to end.
rc = h.station("crew", HOVER % 15 + "steps:\n" + BOX + """  - wait: {topic: object_pose, count: 5, timeout_s: 20}
  - advance: 1
""", extra=["--security", security("station")], timeout=60)
poses = h.read("crew", "object_pose")
h.check(len(poses) >= 5 and all(p["object_id"] == "box1" for p in poses),
        "the authorized station got %d poses of its box" % len(poses))
crew_status = h.read("crew", "server_status")
h.check(any(s["aircraft_count"] == 1 for s in crew_status),
        "the daemon counted the authorized station's aircraft (max %s)"
        % max([s["aircraft_count"] for s in crew_status] or [None]))

h.stop(observer, signal.SIGTERM, timeout=10)
obs = h.read("observer", "server_status")
h.check(len(obs) >= 20 and any(s["aircraft_count"] == 1 for s in obs),
        "the observer (read-only grant) read %d ServerStatus, the crew's aircraft among them"
        % len(obs))
late = [s["aircraft_count"] for s in obs if t2 <= s["wall"] <= t3]
h.check(len(late) >= 5 and all(c == 0 for c in late),
        "no aircraft from the observer's attempt (%d statuses during it, counts %s)"
        % (len(late), sorted(set(late))))
h.stop(daemon)
h.finish()

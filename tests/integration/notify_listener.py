#!/usr/bin/env python3
"""A stand-in for systemd's NOTIFY_SOCKET, for tests of a Type=notify daemon.

Binds an AF_UNIX datagram socket (a file path, or an abstract name starting
with '@'), then prints one line per datagram received, flushed at once:

    <seconds since bind, 6 decimals> TAB <sender pid> TAB <assignment> [TAB <assignment>...]

e.g. "0.412233\t4711\tREADY=1" or
"3.100020\t4711\tRELOADING=1\tMONOTONIC_USEC=123456789". The sender pid comes
from SCM_CREDENTIALS (0 if the kernel gave none).

Exits 0 when a datagram contains the --until assignment (e.g. STOPPING=1),
1 when --timeout seconds pass first, 0 on SIGTERM/SIGINT. A file socket is
removed on exit.

Use: start it, wait until the socket exists (file form) or for the
"listening" line on stderr, then start the daemon with NOTIFY_SOCKET=<socket>
and WATCHDOG_USEC=<period in us> (leave WATCHDOG_PID unset: it must be the
daemon's pid, unknown before it starts, and sd_watchdog_enabled(3) accepts
its absence). Example:

    python3 notify_listener.py --socket "$dir/notify.sock" --until STOPPING=1 \
        --timeout 30 > "$dir/notify.log" &
    NOTIFY_SOCKET=$dir/notify.sock WATCHDOG_USEC=1000000 rotorwashd ... &
"""
import argparse
import os
import signal
import socket
import struct
import sys
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--socket", required=True,
                        help="socket path, or @name for an abstract socket")
    parser.add_argument("--until", default=None,
                        help="exit 0 after a datagram with this assignment")
    parser.add_argument("--timeout", type=float, default=None,
                        help="exit 1 after this many seconds (default: never)")
    args = parser.parse_args()

    abstract = args.socket.startswith("@")
    address = "\0" + args.socket[1:] if abstract else args.socket
    if not abstract and os.path.exists(args.socket):
        os.unlink(args.socket)
    sock = socket.socket(socket.AF_UNIX, socket.SOCK_DGRAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_PASSCRED, 1)
    sock.bind(address)

    def cleanup():
        sock.close()
        if not abstract and os.path.exists(args.socket):
            os.unlink(args.socket)

    def on_signal(signum, frame):
        cleanup()
        sys.exit(0)

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)

    start = time.monotonic()
    print("listening on " + args.socket, file=sys.stderr, flush=True)
    creds_size = struct.calcsize("3i")
    try:
        while True:
            if args.timeout is not None:
                left = args.timeout - (time.monotonic() - start)
                if left <= 0:
                    print("timeout after %.1f s" % args.timeout, file=sys.stderr, flush=True)
                    return 1
                sock.settimeout(left)
            try:
                data, ancdata, _, _ = sock.recvmsg(65536, socket.CMSG_SPACE(creds_size))
            except socket.timeout:
                continue
            t = time.monotonic() - start
            pid = 0
            for level, kind, payload in ancdata:
                if level == socket.SOL_SOCKET and kind == socket.SCM_CREDENTIALS:
                    pid = struct.unpack("3i", payload[:creds_size])[0]
            fields = [f for f in data.decode("utf-8", "replace").split("\n") if f]
            print("%.6f\t%d\t%s" % (t, pid, "\t".join(fields)), flush=True)
            if args.until is not None and args.until in fields:
                return 0
    finally:
        cleanup()


if __name__ == "__main__":
    sys.exit(main())

"""rotorwashd end to end, driven clock in lockstep: a 10 ft (3.048 m) cable of
20 segments hangs from the hook of a UH-60A weighing 1 N (so its wash is
negligible) 10 m up; at t = 2 s the aircraft steps 0.3 m sideways in 0.25 s
and the cable swings. Its free end, measured from CableState, swings at the
hanging chain's first mode, f = (2.405 / 4 pi) sqrt(g / L) = 0.343 Hz, within
3 % (a 20-link chain's first mode is within 0.1 % of the continuous one)."""
import math

from station_harness import Harness

h = Harness()

L = 3.048
G = 9.80665
F_CHAIN = 2.4048 / (4 * math.pi) * math.sqrt(G / L)
STEP_T, STEP_Y = 2.0, 0.3
END_T = 16.0
FIT_FROM = STEP_T + 1.0

script = """
clock: driven
rate_hz: 20
lockstep: true
wait_for_daemon_s: 15
aircraft:
  - id: h60
    type: UH-60A
    weight_n: 1
    keyframes:
      - {t: 0, position: [0, 0, 10]}
      - {t: %g, position: [0, 0, 10]}
      - {t: %g, position: [0, %g, 10]}
# A person: a PersonnelHazard every frame paces the lockstep until the cable
# is there.
personnel:
  - {person_id: marshal, position: [0, 20, 0], heading_rad: 0}
steps:
  - advance: 0.5
  - objects:
      - {object_id: sling, shape: CABLE, dimensions: [0.0127, 0, %g], mass_kg: 2,
         cable_segments: 20, attached_to: h60}
  - until: %g
""" % (STEP_T, STEP_T + 0.25, STEP_Y, L, END_T)

daemon = h.start_daemon(h.daemon_config(clock="driven", grid_hz=0.5))
rc = h.wait(h.start_station("crew", script, extra=["--skip", "wake_geometry,hazard_grid"]), 120)
h.check(rc == 0, "station ran its script (exit %s): %s" % (rc, h.tail("crew.err", 5).strip()))
h.stop(daemon)

cables = [s for s in h.read("crew", "cable_state") if s["object_id"] == "sling"]
h.check(len(cables) > 100, "%d CableState samples" % len(cables))
if cables:
    h.check(all(len(s["nodes"]) == 21 for s in cables), "21 nodes (20 segments) from hook to free end")
    top, end = cables[-1]["nodes"][0], cables[-1]["nodes"][-1]
    h.check(abs(math.dist(top, end) - L) < 0.1 * L, "cable hangs its length (%.3f m)" % math.dist(top, end))
    ts = [s["sim_time"] for s in cables if s["sim_time"] >= FIT_FROM]
    ys = [s["nodes"][-1][1] - s["nodes"][0][1] for s in cables if s["sim_time"] >= FIT_FROM]
    amp = (max(ys) - min(ys)) / 2 if ys else 0
    h.check(amp > 0.02, "the free end swings (amplitude %.3f m about the hook)" % amp)

    def residual(f):
        # Least-squares fit of y = a cos + b sin + c at frequency f.
        w = 2 * math.pi * f
        cols = [[math.cos(w * t) for t in ts], [math.sin(w * t) for t in ts], [1.0] * len(ts)]
        m = [[sum(a * b for a, b in zip(ci, cj)) for cj in cols] for ci in cols]
        r = [sum(a * y for a, y in zip(ci, ys)) for ci in cols]
        # Solve the 3 x 3 normal equations (Cramer's rule).
        def det(a):
            return (a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
                    - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                    + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]))
        d = det(m)
        coef = []
        for k in range(3):
            mk = [row[:] for row in m]
            for i in range(3):
                mk[i][k] = r[i]
            coef.append(det(mk) / d)
        return sum((y - (coef[0] * c + coef[1] * s + coef[2])) ** 2
                   for y, c, s in zip(ys, cols[0], cols[1]))

    if len(ts) > 50:
        fs = [0.2 + 0.001 * i for i in range(301)]
        best = min(fs, key=residual)
        lo, hi = best - 0.002, best + 0.002
        for _ in range(30):  # Golden-section refinement.
            a, b = lo + 0.382 * (hi - lo), lo + 0.618 * (hi - lo)
            if residual(a) < residual(b):
                hi = b
            else:
                lo = a
        f = (lo + hi) / 2
        h.check(abs(f / F_CHAIN - 1) < 0.03,
                "swing frequency %.4f Hz vs the chain's first mode %.4f Hz (%.1f %%, within 3 %%)"
                % (f, F_CHAIN, 100 * (f / F_CHAIN - 1)))
h.finish()

# F-35B-like lift-fan STOVL aircraft in jet-borne hover: shaft-driven lift
# fan behind the cockpit, the engine's three-bearing swivel main nozzle
# turned down, and two roll posts in the wings (Rolls-Royce LiftSystem with
# the F135-PW-600). No rotors: the wash is the jet model of rw/core/jet.h.
# Body frame: x forward, y left, z up; reference point = the centre of
# gravity, estimated where the lift thrusts balance in pitch (below).
# Sources: Rolls-Royce LiftSystem figures as published (e.g. Rolls-Royce
# and Pratt & Whitney press material, summarised in Wikipedia, "Rolls-Royce
# LiftSystem"): in vertical lift the LiftFan gives 20,000 lbf, each roll
# post 1,950 lbf, the three-bearing swivel module 18,000 lbf (41,900 lbf in
# all); LiftFan diameter 50 in (1.27 m). Length 15.6 m, span 10.7 m
# (Lockheed Martin). Every other value is an estimate, reasoned below.
name: F-35B
# Estimate: a vertical landing at 38,000 lb (169.0 kN): empty about
# 32,300 lb (Lockheed Martin) plus fuel and stores for a recovery, below the
# 41,900 lbf the lift system gives. x 4.44822 N/lb.
default_gross_weight_n: 169032.4
# No cargo hook; the format needs a point: 1.5 m under the reference point.
hook_offset_m: [0.0, 0.0, -1.5]
jets:
  # Shares = published thrust / 41,900 lbf, so that they sum to 1.
  - name: lift_fan
    # Estimate: about 4 m ahead of the centre of gravity (the fan sits
    # behind the cockpit, ~4.5 m from the nose of a 15.6 m aircraft), exit
    # (vane box nozzle) on the fuselage underside ~1 m below the reference.
    exit_offset_m: [4.0, 0.0, -1.0]
    direction: [0.0, 0.0, -1.0]          # Vanes straight down in hover.
    exit_diameter_m: 1.27                # The fan's 50 in (exit area taken equal to the fan's: estimate).
    thrust_share: 0.4773270              # 20,000 / 41,900.
    # Estimate: fan air, pressure ratio ~1.3-1.4 on a 288 K day: ~30 K warmer.
    exit_temperature_k: 320.0
  - name: main_nozzle
    # Pitch balance: 0.4773 x 4.0 + 2 x 0.0465 x (-0.5) + 0.4296 x_m = 0
    # gives x_m = -4.34 m, the swivelled nozzle under the rear fuselage.
    exit_offset_m: [-4.34, 0.0, -1.2]
    direction: [0.0, 0.0, -1.0]          # Swivelled 90 deg down in hover.
    # Estimate: the area that passes 72.6 kN (0.4296 x 169 kN) of 1200 K gas
    # at ~600 m/s at ambient pressure: 0.69 m^2, D = 0.93 m.
    exit_diameter_m: 0.93
    thrust_share: 0.4295942              # 18,000 / 41,900.
    # Estimate: dry (no afterburner) mixed exhaust in STOVL mode, the
    # ~1,700 F (1200 K) quoted in public accounts of F-35B deck heating.
    exit_temperature_k: 1200.0
  - name: roll_post_left
    # Estimate: in the wings about 2.9 m out (55 % of the 5.35 m half-span),
    # just behind the centre of gravity, on the wing's lower surface.
    exit_offset_m: [-0.5, 2.9, -0.5]
    direction: [0.0, 0.0, -1.0]
    # Estimate: 7.9 kN of 480 K bypass air at ~400 m/s: 0.067 m^2, D = 0.29 m.
    exit_diameter_m: 0.29
    thrust_share: 0.0465394              # 1,950 / 41,900.
    # Estimate: bypass air behind a fan of pressure ratio ~5 (F135): ~480 K.
    exit_temperature_k: 480.0
  - name: roll_post_right
    exit_offset_m: [-0.5, -2.9, -0.5]    # Mirror of the left one.
    direction: [0.0, 0.0, -1.0]
    exit_diameter_m: 0.29
    thrust_share: 0.0465394
    exit_temperature_k: 480.0

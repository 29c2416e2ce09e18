# AV-8B-like four-nozzle vectored-thrust aircraft in jet-borne hover: one
# Rolls-Royce Pegasus (F402-RR-408) with two front (fan air, cold) and two
# rear (core, hot) swivelling nozzles on the fuselage sides. No rotors: the
# wash is the jet model of rw/core/jet.h.
# Body frame: x forward, y left, z up; reference point = the centre of
# gravity, which the four nozzles straddle (the Pegasus' nozzle layout puts
# the thrust centre at the centre of gravity).
# Sources: F402-RR-408 rated thrust 23,500 lbf (Rolls-Royce; Wikipedia,
# "Rolls-Royce Pegasus"); AV-8B empty weight about 13,970 lb, length 14.1 m
# (Boeing / US Navy fact file). The thrust split, positions, diameters and
# temperatures are not published in detail: estimates, reasoned below.
name: AV-8B
# Estimate: a vertical landing at 19,000 lb (84.5 kN): empty 13,970 lb plus
# ~5,000 lb of fuel and stores, below the 23,500 lbf rating. x 4.44822 N/lb.
default_gross_weight_n: 84516.2
# No cargo hook; the format needs a point: 1.2 m under the reference point.
hook_offset_m: [0.0, 0.0, -1.2]
jets:
  # Estimate of the split: the fan (bypass ratio ~1.3) stream through the
  # front pair carries ~58 % of the thrust, the hot core through the rear
  # pair ~42 %: 0.29 + 0.29 + 0.21 + 0.21 = 1.
  # Positions: front pair 0.85 m ahead of and rear pair 1.17 m behind the
  # centre of gravity, balancing in pitch (0.58 x 0.85 = 0.42 x 1.17);
  # sides of the fuselage, ~0.7 m below the reference point (estimates).
  - name: front_left
    exit_offset_m: [0.85, 1.1, -0.7]
    direction: [0.0, 0.0, -1.0]          # Nozzles turned 90 deg down in hover.
    # Estimate: 24.5 kN of 380 K fan air at ~370 m/s: 0.19 m^2, D = 0.50 m.
    exit_diameter_m: 0.50
    thrust_share: 0.29
    # Estimate: fan pressure ratio ~2.3 on a 288 K day: ~380 K.
    exit_temperature_k: 380.0
  - name: front_right
    exit_offset_m: [0.85, -1.1, -0.7]
    direction: [0.0, 0.0, -1.0]
    exit_diameter_m: 0.50
    thrust_share: 0.29
    exit_temperature_k: 380.0
  - name: rear_left
    exit_offset_m: [-1.17, 0.9, -0.7]
    direction: [0.0, 0.0, -1.0]
    # Estimate: 17.7 kN of 940 K gas at ~550 m/s: 0.16 m^2, D = 0.45 m.
    exit_diameter_m: 0.45
    thrust_share: 0.21
    # Estimate: the ~670 C hot-nozzle exhaust of the Pegasus in hover.
    exit_temperature_k: 940.0
  - name: rear_right
    exit_offset_m: [-1.17, -0.9, -0.7]
    direction: [0.0, 0.0, -1.0]
    exit_diameter_m: 0.45
    thrust_share: 0.21
    exit_temperature_k: 940.0

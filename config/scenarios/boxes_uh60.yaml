# Reference design Figure 10 study: identical boxes of 6 sq ft frontal area
# (1 ft radial x 2 ft wide x 3 ft tall; the 2 x 3 ft = 0.557 m^2 face towards
# the rotor) in the outwash of a UH-60A hovering at 15 ft (4.57 m) hub height
# over the site origin, all 12 m (about 1.5 rotor radii) from the rotor axis
# on bearings 90 deg apart (so they do not interfere). They differ only in
# mass (tests/physics/rotorwash_test.cc): the 0.25 kg box (an empty foam box)
# is thrown into the air and bounces, the 1 kg box tips, hops ~3 cm and is
# blown outward along the ground, the 60 kg box tips over and comes to rest,
# the 150 kg box stands. Where the lightest flies is chaotic (it meets the
# wake's vortices at its own phase): the test counts eight of them.
#   rotorwash-sim --aircraft UH-60A --hub 0,0,4.57 \
#     --objects config/scenarios/boxes_uh60.yaml --duration 10 --out /tmp/fig10
# Field names and defaults: server/include/rw/server/object_config.h.
- object_id: box_light
  shape: BOX
  dimensions: [0.3048, 0.6096, 0.9144]   # x radial 1 ft, y 2 ft, z 3 ft
  mass_kg: 1.0
  friction: 0.6
  restitution: 0.3
  initial_position: [12.0, 0.0, 0.4572]
- object_id: box_heavy
  shape: BOX
  dimensions: [0.3048, 0.6096, 0.9144]
  mass_kg: 60.0
  friction: 0.6
  restitution: 0.3
  initial_position: [0.0, 12.0, 0.4572]
  initial_orientation: [0.7071067811865476, 0, 0, 0.7071067811865476]   # 90 deg about z: x radial.
- object_id: box_control
  shape: BOX
  dimensions: [0.3048, 0.6096, 0.9144]
  mass_kg: 150.0
  friction: 0.6
  restitution: 0.3
  initial_position: [-12.0, 0.0, 0.4572]
  initial_orientation: [0.0, 0, 0, 1.0]                      # 180 deg about z.
- object_id: box_lightest
  shape: BOX
  dimensions: [0.3048, 0.6096, 0.9144]
  mass_kg: 0.25
  friction: 0.6
  restitution: 0.3
  initial_position: [0.0, -12.0, 0.4572]
  initial_orientation: [0.7071067811865476, 0, 0, -0.7071067811865476]  # 270 deg about z.

# Source: the reference design (2008) that this project reproduces, Figures 9
# and 10 (issue 12's scenario list): a UH-60A hovering at 15 ft over the
# ground, identical boxes of 6 sq ft facing the rotor and different masses;
# the heaviest tips and stops, the lightest is thrown and bounces.
# Here: six 1 x 2 x 3 ft boxes (the 2 x 3 ft = 0.557 m^2 face towards the
# rotor axis, as in boxes_uh60.yaml) 12 m (about 1.5 R) from the axis on
# bearings 60 deg apart, of 0.25, 1, 5, 20, 60 and 150 kg; hub 15 ft
# (4.572 m). What the model gives for the same boxes (150 kg stands, 60 kg
# tips and rests, 1 kg is blown out along the ground, 0.25 kg is thrown) is
# in physics/README.md ("Figure 10"). A marshal stands 25 m out and a flow
# query samples the outwash profile at 1.5 R and 2.5 R.
# Driven clock in lockstep (start rotorwashd with frame.clock: driven):
#   rotorwash-station run config/scenarios/h60_boxes_mass_sweep.yaml \
#       --record sweep.sqlite --record-inputs --domain N
#   rotorwash-station report sweep.sqlite --plots sweep_plots
# Format: server/tools/rotorwash-station/README.md.
name: h60_boxes_mass_sweep (reference design Fig. 9/10)
clock: driven
rate_hz: 20
lockstep: true
wait_for_daemon_s: 15
aircraft:
  - id: h60
    type: UH-60A                # weight: the catalog's default gross weight (97.9 kN)
    keyframes:
      - {t: 0, position: [0, 0, 4.572]}
personnel:
  - {person_id: marshal, position: [0, -25, 0], heading_rad: 1.5708}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  # A flow query is volatile: sent once the daemon reads (its first status).
  - wait: {status: RUNNING, timeout_s: 15}
  - flow_query: {query_id: outwash, points: [[12.27, 0, 0.25], [12.27, 0, 0.5], [12.27, 0, 1.0],
                                             [12.27, 0, 2.0], [20.45, 0, 0.25], [20.45, 0, 0.5],
                                             [20.45, 0, 1.0], [20.45, 0, 2.0]]}
  - advance: 3                  # the wake grows before the boxes are placed
  - objects:
      - {object_id: box_0p25kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 0.25,
         restitution: 0.3, initial_position: [12.0, 0, 0.4572]}
      - {object_id: box_1kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 1,
         restitution: 0.3, initial_position: [6.0, 10.392305, 0.4572],
         initial_orientation: [0.8660254037844386, 0, 0, 0.5]}
      - {object_id: box_5kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 5,
         restitution: 0.3, initial_position: [-6.0, 10.392305, 0.4572],
         initial_orientation: [0.5, 0, 0, 0.8660254037844386]}
      - {object_id: box_20kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 20,
         restitution: 0.3, initial_position: [-12.0, 0, 0.4572], initial_orientation: [0, 0, 0, 1]}
      - {object_id: box_60kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 60,
         restitution: 0.3, initial_position: [-6.0, -10.392305, 0.4572],
         initial_orientation: [0.5, 0, 0, -0.8660254037844386]}
      - {object_id: box_150kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 150,
         restitution: 0.3, initial_position: [6.0, -10.392305, 0.4572],
         initial_orientation: [0.8660254037844386, 0, 0, -0.5]}
  - advance: 12
  - log: "h60_boxes_mass_sweep done"

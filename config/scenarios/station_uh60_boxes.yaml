# rotorwash-station script: a UH-60A hovering at 15 ft (4.572 m) over the site
# origin with four 0.75 m boxes at 1.5 R (12.27 m) of different masses (the
# issue 10 mass sweep: the 0.2 kg box is thrown, the 3 kg box is blown along
# the ground, the 600 kg box stays), a person on the 30 m line and a standing
# flow query. Driven clock in lockstep with the daemon (start rotorwashd with
# frame.clock: driven), so it runs as fast as the daemon and gives the same
# result every time:
#   rotorwashd --config my_driven.yaml --domain 7 &
#   rotorwash-station run config/scenarios/station_uh60_boxes.yaml --record /tmp/rec --domain 7
# Format: server/tools/rotorwash-station/README.md.
clock: driven
rate_hz: 20
lockstep: true
aircraft:
  - id: h60
    type: UH-60A                # weight: the catalog's default gross weight
    keyframes:
      - {t: 0, position: [0, 0, 4.572]}
personnel:
  - {person_id: marshal, position: [0, 30, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  - flow_query: {query_id: profile, points: [[12.27, 0, 0.5], [12.27, 0, 1.0], [12.27, 0, 2.0]]}
  - advance: 3                  # the wake grows before the boxes are placed
  - objects:
      - {object_id: box_0p2kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 0.2,
         initial_position: [12.27, 0, 0.375]}
      - {object_id: box_3kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 3,
         initial_position: [0, 12.27, 0.375]}
      - {object_id: box_600kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 600,
         initial_position: [-12.27, 0, 0.375]}
      - {object_id: box_far, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 3,
         initial_position: [45, 0, 0.375]}
  - advance: 5
  - log: "done: poses in object_pose.jsonl, grids in hazard_grid.jsonl"

# The demo's scenario (docker/demo.sh), in real time against the shipped
# config/rotorwashd.yaml: a UH-60A hovering at 15 ft (hub 4.572 m) over the
# site origin with four 0.75 m boxes of different masses at 1.5 R (12.27 m)
# and one 45 m out, a marshal 20 m out and a standing flow query. The 0.2 kg
# box is thrown, the 3 kg box is blown along the ground, the 600 kg box and
# the far box stay. Format: server/tools/rotorwash-station/README.md.
name: demo UH-60A hover, realtime
clock: realtime
rate_hz: 20
aircraft:
  - id: h60
    type: UH-60A                # weight: the catalog's default gross weight
    keyframes:
      - {t: 0, position: [0, 0, 4.572]}
personnel:
  - {person_id: marshal, position: [0, 20, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  - flow_query: {query_id: profile, points: [[12.27, 0, 0.5], [12.27, 0, 1.0], [12.27, 0, 2.0]]}
  - advance: 4                  # the wake grows before the boxes are placed
  - objects:
      - {object_id: box_0p2kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 0.2,
         initial_position: [12.27, 0, 0.375]}
      - {object_id: box_3kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 3,
         initial_position: [0, 12.27, 0.375]}
      - {object_id: box_600kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 600,
         initial_position: [-12.27, 0, 0.375]}
      - {object_id: box_far, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 3,
         initial_position: [45, 0, 0.375]}
  - advance: 8
  - log: "demo done"

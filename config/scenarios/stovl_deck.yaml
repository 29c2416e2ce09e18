# An F-35B-like lift-fan aircraft (config/aircraft/F-35B.yaml) in jet-borne
# hover with its exits 10 m above the deck (reference point 11 m up) over
# the site origin, against the shipped config/rotorwashd.yaml (realtime
# clock, the deck plane at 0), with 0.75 m boxes on the deck, a marshal
# 25 m out and a standing flow query at 15 m. What the boxes do is in
# core/README.md (jet wash). Run (loopback DDS, inside /work/isolate or any
# private network namespace):
#   build/bin/rotorwashd --config config/rotorwashd.yaml &
#   build/bin/rotorwash-station run config/scenarios/stovl_deck.yaml \
#     --record /tmp/stovl --skip wake_geometry
# Format: server/tools/rotorwash-station/README.md.
name: STOVL lift-fan hover over the deck, realtime
clock: realtime
rate_hz: 20
aircraft:
  - id: f35
    type: F-35B                 # weight: the catalog's default (169 kN)
    keyframes:
      - {t: 0, position: [0, 0, 11.0]}
personnel:
  - {person_id: marshal, position: [0, 25, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  - flow_query: {query_id: outwash, points: [[15, 0, 0.5], [15, 0, 1.0], [15, 0, 2.0]]}
  - advance: 1                  # the jet wash is quasi-steady: no wake to grow
  - objects:
      - {object_id: box_3kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 3,
         initial_position: [15, 0, 0.375]}
      - {object_id: box_50kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 50,
         initial_position: [0, 15, 0.375]}
      - {object_id: box_600kg, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 600,
         initial_position: [-15, 0, 0.375]}
      - {object_id: box_far, shape: BOX, dimensions: [0.75, 0.75, 0.75], mass_kg: 50,
         initial_position: [0, -60, 0.375]}
  - advance: 6
  - log: "stovl deck done"

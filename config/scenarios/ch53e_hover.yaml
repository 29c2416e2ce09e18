# Source: issue 12's scenario list ("the heavy lifter"), after the reference
# design (2008) hover cases: a CH-53E (7 blades, 79 ft rotor, 73,500 lb;
# PHYSICS.md, config/aircraft/CH-53E.yaml) hovering with its hub at 30 ft
# (9.144 m) over the origin, the mass sweep of Fig. 10 (1 x 2 x 3 ft boxes,
# 6 sq ft facing the rotor) at 1.5 R (18 m) on four bearings, and
# persons at 2 R and 3 R: at four times the UH-60A's weight the outwash
# throws what the UH-60A only slides.
#   rotorwash-station run config/scenarios/ch53e_hover.yaml --record ch53e.sqlite \
#       --record-inputs --domain N
# Format: server/tools/rotorwash-station/README.md.
name: ch53e_hover
clock: driven
rate_hz: 20
lockstep: true
wait_for_daemon_s: 15
aircraft:
  - id: ch53e
    type: CH-53E                # weight: the catalog's default (73,500 lb)
    keyframes:
      - {t: 0, position: [0, 0, 9.144]}
personnel:
  - {person_id: at_2R, position: [0, 24.08, 0], heading_rad: 0}
  - {person_id: at_3R, position: [0, -36.12, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  # A flow query is volatile: sent once the daemon reads (its first status).
  - wait: {status: RUNNING, timeout_s: 15}
  - flow_query: {query_id: outwash, points: [[18.06, 0, 0.25], [18.06, 0, 0.5], [18.06, 0, 1.0],
                                             [18.06, 0, 2.0], [30.1, 0, 0.25], [30.1, 0, 0.5],
                                             [30.1, 0, 1.0], [30.1, 0, 2.0]]}
  - advance: 3
  - objects:
      - {object_id: box_1kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 1,
         restitution: 0.3, initial_position: [18.06, 0, 0.4572]}
      - {object_id: box_20kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 20,
         restitution: 0.3, initial_position: [0, 18.06, 0.4572],
         initial_orientation: [0.7071067811865476, 0, 0, 0.7071067811865476]}
      - {object_id: box_60kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 60,
         restitution: 0.3, initial_position: [-18.06, 0, 0.4572], initial_orientation: [0, 0, 0, 1]}
      - {object_id: box_150kg, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 150,
         restitution: 0.3, initial_position: [0, -18.06, 0.4572],
         initial_orientation: [0.7071067811865476, 0, 0, -0.7071067811865476]}
  - advance: 12
  - log: "ch53e_hover done"

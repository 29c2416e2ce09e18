# Source: issue 12's scenario list ("the tiltrotor"), after the reference
# design (2008) hover cases: an XV-15 tiltrotor (two 3-bladed 25 ft rotors,
# 13,000 lb design gross weight; PHYSICS.md, config/aircraft/XV-15.yaml) in
# helicopter mode hovering with its hubs 6 m over the origin (the
# hub height in ground effect is not in the sources: 6 m is a choice), boxes
# ahead, abeam and astern (the rotors sit on the wing, along y; their two
# outwashes meet in the fountain plane y = 0, which the boxes ahead and
# astern stand in), a flow query ahead and abeam.
#   rotorwash-station run config/scenarios/xv15_hover.yaml --record xv15.sqlite \
#       --record-inputs --domain N
# Format: server/tools/rotorwash-station/README.md.
name: xv15_hover
clock: driven
rate_hz: 20
lockstep: true
wait_for_daemon_s: 15
aircraft:
  - id: xv15
    type: XV-15                 # weight: the catalog's default (13,000 lb)
    keyframes:
      - {t: 0, position: [0, 0, 6.0]}
personnel:
  - {person_id: marshal, position: [20, 0, 0], heading_rad: 3.1416}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  # A flow query is volatile: sent once the daemon reads (its first status).
  - wait: {status: RUNNING, timeout_s: 15}
  - flow_query: {query_id: outwash, points: [[11.43, 0, 0.25], [11.43, 0, 0.5], [11.43, 0, 1.0],
                                             [11.43, 0, 2.0], [0, 15, 0.25], [0, 15, 0.5],
                                             [0, 15, 1.0], [0, 15, 2.0]]}
  - advance: 3
  - objects:
      - {object_id: box_nose, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 2,
         initial_position: [11.43, 0, 0.25]}
      - {object_id: box_wing, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 2,
         initial_position: [0, 15, 0.25]}
      - {object_id: box_tail, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 2,
         initial_position: [-22.86, 0, 0.25]}
  - advance: 12
  - log: "xv15_hover done"

# Source: the reference design (2008) that this project reproduces, Figure 11
# (issue 12's scenario list): a UH-60A hovering 15 ft above an LPD-class
# flight deck in an 18 kt wind from 45 degrees to starboard, a dozen boxes on
# deck, object-object and object-deck collisions, some leave the deck.
# Site frame: the origin on the flight deck under the hover point, x forward
# (towards the bow), y to port, z up, so the deck is the daemon's landing
# surface at z = 0. Wind over the deck 18 kt = 9.26 m/s from 45 deg to
# starboard of the bow, blowing towards aft-port: (-6.548, 6.548, 0) m/s;
# the ship's own speed is folded into it (ship_velocity 0). With the shipped
# physics.yaml the deck is an infinite plane; a finite deck with edges
# (physics.yaml ground.finite_deck: true, deck_size_m; the LPD's deck size
# is not in the sources, so set it for the ship at hand) lets boxes blown
# past its edges fall. Twelve boxes (1 x 2 x 3 ft, 6 sq ft face, as in
# Fig. 10, 3 to 40 kg) stand in two rows to port and starboard and two stacks
# of two forward, so that they collide with each other and with the deck;
# two deck crew stand aft. The UH-60A approaches from astern, hovers 20 s,
# and departs.
#   rotorwash-station run config/scenarios/h60_lpd_crosswind.yaml \
#       --record lpd.sqlite --record-inputs --domain N
#   rotorwash-station report lpd.sqlite --plots lpd_plots
# Format: server/tools/rotorwash-station/README.md.
name: h60_lpd_crosswind (reference design Fig. 11)
clock: driven
rate_hz: 20
lockstep: true
wait_for_daemon_s: 15
aircraft:
  - id: h60
    type: UH-60A
    interpolation: smooth
    keyframes:
      - {t: 0, position: [-40, 0, 12]}       # astern and above the deck
      - {t: 8, position: [0, 0, 4.572]}      # 15 ft hub height over the spot
      - {t: 28, position: [0, 0, 4.572]}
      - {t: 36, position: [30, 20, 15]}      # departs forward, to port
personnel:
  - {person_id: lso, position: [-18, -8, 0], heading_rad: 0}
  - {person_id: deck_crew, position: [-18, 8, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [-6.548, 6.548, 0], air_density_kg_m3: 1.225}
  # A flow query is volatile: sent once the daemon reads (its first status).
  - wait: {status: RUNNING, timeout_s: 15}
  - flow_query: {query_id: outwash, points: [[12.27, 0, 0.25], [12.27, 0, 0.5], [12.27, 0, 1.0],
                                             [12.27, 0, 2.0]]}
  - objects:
      - {object_id: stbd_1, shape: BOX, dimensions: [0.6096, 0.3048, 0.9144], mass_kg: 3,
         restitution: 0.3, initial_position: [-6, -10, 0.4572]}
      - {object_id: stbd_2, shape: BOX, dimensions: [0.6096, 0.3048, 0.9144], mass_kg: 5,
         restitution: 0.3, initial_position: [-2, -10, 0.4572]}
      - {object_id: stbd_3, shape: BOX, dimensions: [0.6096, 0.3048, 0.9144], mass_kg: 10,
         restitution: 0.3, initial_position: [2, -10, 0.4572]}
      - {object_id: stbd_4, shape: BOX, dimensions: [0.6096, 0.3048, 0.9144], mass_kg: 20,
         restitution: 0.3, initial_position: [6, -10, 0.4572]}
      - {object_id: port_1, shape: BOX, dimensions: [0.6096, 0.3048, 0.9144], mass_kg: 3,
         restitution: 0.3, initial_position: [-6, 10, 0.4572]}
      - {object_id: port_2, shape: BOX, dimensions: [0.6096, 0.3048, 0.9144], mass_kg: 5,
         restitution: 0.3, initial_position: [-2, 10, 0.4572]}
      - {object_id: port_3, shape: BOX, dimensions: [0.6096, 0.3048, 0.9144], mass_kg: 10,
         restitution: 0.3, initial_position: [2, 10, 0.4572]}
      - {object_id: port_4, shape: BOX, dimensions: [0.6096, 0.3048, 0.9144], mass_kg: 40,
         restitution: 0.3, initial_position: [6, 10, 0.4572]}
      - {object_id: fwd_a_low, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 20,
         restitution: 0.3, initial_position: [11, -3, 0.4572]}
      - {object_id: fwd_a_top, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 3,
         restitution: 0.3, initial_position: [11, -3, 1.3726]}
      - {object_id: fwd_b_low, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 20,
         restitution: 0.3, initial_position: [11, 3, 0.4572]}
      - {object_id: fwd_b_top, shape: BOX, dimensions: [0.3048, 0.6096, 0.9144], mass_kg: 5,
         restitution: 0.3, initial_position: [11, 3, 1.3726]}
  - until: 40
  - log: "h60_lpd_crosswind done"

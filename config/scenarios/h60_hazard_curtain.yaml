# Source: the reference design (2008) that this project reproduces, Figure 15
# (issue 12's scenario list): the hazard grid around a hovering UH-60A with
# the 30 lb boundary (133 N, the second threshold of config/hazard.yaml, the
# index 1 | 2 boundary), objects inside and outside it.
# Here: hub 15 ft (4.572 m) over the origin; the 133 N contour of this model
# lies near 1.5 R (12 m; tests/integration/uh60_hover_test.py measures it), so
# 3 kg boxes and persons stand at 8 m (inside), 16 m and 24 m (outside) on
# four bearings. report draws the worst index of each cell with the
# boundaries (hazard_map.png); the persons' PersonnelHazard index says on
# which side of the curtain each stands.
#   rotorwash-station run config/scenarios/h60_hazard_curtain.yaml \
#       --record curtain.sqlite --record-inputs --domain N
# Format: server/tools/rotorwash-station/README.md.
name: h60_hazard_curtain (reference design Fig. 15)
clock: driven
rate_hz: 20
lockstep: true
wait_for_daemon_s: 15
aircraft:
  - id: h60
    type: UH-60A
    keyframes:
      - {t: 0, position: [0, 0, 4.572]}
personnel:
  - {person_id: inside_8m, position: [0, 8, 0], heading_rad: 0}
  - {person_id: outside_16m, position: [0, -16, 0], heading_rad: 0}
  - {person_id: outside_24m, position: [-24, 0, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  - advance: 3
  - objects:
      - {object_id: box_in_8m, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 3,
         initial_position: [8, 0, 0.25]}
      - {object_id: box_out_16m, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 3,
         initial_position: [16, 0, 0.25]}
      - {object_id: box_out_24m, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 3,
         initial_position: [0, 24, 0.25]}
      - {object_id: box_in_8m_b, shape: BOX, dimensions: [0.5, 0.5, 0.5], mass_kg: 3,
         initial_position: [-5.657, -5.657, 0.25]}
  - advance: 12
  - log: "h60_hazard_curtain done"

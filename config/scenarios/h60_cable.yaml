# Source: the reference design (2008) that this project reproduces, Figures
# 13 and 14 (issue 12's scenario list): a UH-60A at 25 ft hover with a 10 ft
# cable of 20 segments, 2 in diameter, hanging from the cargo hook, in still
# air and in a crosswind.
# Here: hub 25 ft (7.62 m; the hook is 2.6 m below it, config/aircraft/
# UH-60A.yaml, so the free end is about 2 m above the ground); 10 s in
# still air, then a 3 m/s crosswind along +x for 10 s (the wind of
# cable_uh60.yaml). The cable's mass is not in the sources: 6 kg is assumed
# (a 2 in synthetic sling). The wash is always on over the ICD (the daemon
# runs the aircraft's wake); the wind-alone and root-trailer cases of
# Fig. 13/14 are run with rotorwash-sim (config/scenarios/cable_uh60.yaml,
# results in physics/README.md, "Figure 14"). report plots the free end's
# horizontal deflection from the hook (cable_deflection.png).
#   rotorwash-station run config/scenarios/h60_cable.yaml --record cable.sqlite --domain N
# Format: server/tools/rotorwash-station/README.md.
name: h60_cable (reference design Fig. 13/14)
clock: driven
rate_hz: 20
lockstep: true
wait_for_daemon_s: 15
aircraft:
  - id: h60
    type: UH-60A
    keyframes:
      - {t: 0, position: [0, 0, 7.62]}
# A marshal 20 m out: a PersonnelHazard every frame paces the lockstep.
personnel:
  - {person_id: marshal, position: [0, 20, 0], heading_rad: 0}
steps:
  - environment: {site_id: site, wind: [0, 0, 0], air_density_kg_m3: 1.225}
  # The cable is written once the daemon has made frames with the aircraft:
  # written in the same tick as the aircraft's first state, it is thrown
  # (reset at 207 m/s and removed) in the first frame.
  - advance: 0.5
  - objects:
      - {object_id: sling, shape: CABLE, dimensions: [0.0508, 0, 3.048], mass_kg: 6,
         cable_segments: 20, attached_to: h60}
  - advance: 9.5                # still air
  - environment: {site_id: site, wind: [3, 0, 0], air_density_kg_m3: 1.225}
  - log: "crosswind 3 m/s"
  - advance: 10
  - log: "h60_cable done"

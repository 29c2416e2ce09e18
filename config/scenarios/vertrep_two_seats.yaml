# Source: issue 12's scenario list (vertical replenishment, VERTREP), after
# the reference design (2008) deck cases: a load pick-up with personnel on
# deck whose PersonnelHazard shows on the map, and two stations watching.
# A UH-60A approaches from astern over the deck (site origin on the deck,
# x forward, y to port), comes to a 25 ft (7.62 m hub) hover over a 500 kg
# cargo pallet with its sling hanging from the hook, holds 15 s while the
# hook-up man and the signalman stand by the load, then climbs away. The
# ICD has no joint between a cable's free end and an object, so the hook-up
# itself is not modelled: the pallet stays on deck and the sling swings in
# the wash. Wind over the deck 5 m/s from the bow. Two instructor seats watch without publishing:
#   rotorwash-station watch --record seat1.sqlite --domain N &
#   rotorwash-station watch --record seat2.sqlite --domain N &
#   rotorwash-station run config/scenarios/vertrep_two_seats.yaml \
#       --record vertrep.sqlite --record-inputs --domain N
# Format: server/tools/rotorwash-station/README.md.
name: vertrep_two_seats
clock: driven
rate_hz: 20
lockstep: true
wait_for_daemon_s: 15
aircraft:
  - id: h60
    type: UH-60A
    interpolation: smooth
    keyframes:
      - {t: 0, position: [-50, 0, 20]}
      - {t: 10, position: [0, 0, 7.62]}
      - {t: 25, position: [0, 0, 7.62]}
      - {t: 33, position: [20, 0, 25]}
personnel:
  - {person_id: hookup_man, position: [1.5, 2.0, 0], heading_rad: 0}
  - {person_id: signalman, position: [10, -6, 0], heading_rad: 3.1416}
steps:
  - environment: {site_id: site, wind: [-5, 0, 0], air_density_kg_m3: 1.225}
  - objects:
      - {object_id: pallet, shape: BOX, dimensions: [1.2, 1.0, 1.0], mass_kg: 500,
         initial_position: [0, 0, 0.5]}
  # The sling is written once the daemon has made frames with the aircraft
  # (written with its first state, a cable is thrown in the first frame).
  - advance: 0.5
  - objects:
      - {object_id: sling, shape: CABLE, dimensions: [0.0254, 0, 3.048], mass_kg: 4,
         cable_segments: 20, attached_to: h60}
  - until: 35
  - log: "vertrep_two_seats done"

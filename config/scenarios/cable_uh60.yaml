# Reference design Figure 14 study: a 10 ft (3.048 m) slung cable of 20 links
# hanging from the hook of a hovering UH-60A (hook 2.6 m below the hub), here
# at 25 ft hub height (free end 2 m above the ground). With the default wake
# (tip vortices only) the downwash runs along the hanging cable and it hangs
# steady. With root trailers (the inboard wake the hook hangs in) it is
# buffeted far more than in the wind alone: tests/physics/rotorwash_cable_test.cc.
#   rotorwash-sim --aircraft UH-60A --hub 0,0,7.62 --wind 3,0,0 \
#     --root-trailer 1 --azimuth-step-deg 6 \
#     --objects config/scenarios/cable_uh60.yaml --duration 10 --out /tmp/fig14
# Field names and defaults: server/include/rw/server/object_config.h.
- object_id: sling
  shape: CABLE
  dimensions: [0.0127, 0, 3.048]   # 1/2 in diameter, 10 ft long
  mass_kg: 2.0
  cable_segments: 20
  attached_to: aircraft

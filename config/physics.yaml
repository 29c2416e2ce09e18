# Physics of the objects in the wash: the ODE solver, the sub-steps, the
# aerodynamic-load options and the landing surface of the site. Loaded into
# rw::physics::WorldParams by rw::server::LoadPhysicsConfig and validated by
# ValidateWorldParams (physics/include/rw/physics/world.h documents every
# field); a bad value is an error naming the key, never a silent clamp. Every
# key is optional: the values below are the defaults. SI units.

gravity_m_s2: 9.80665            # Gravitational acceleration along -z, >= 0.
air_density_kg_m3: 1.225         # Air density, > 0 (sea level ISA).
substeps_per_frame: 12           # Fixed ODE sub-steps per frame (blade passage), 1..1000:
                                 # 1/17.19 s / 12 = 4.8 ms for the UH-60A.
quick_step: false                # false: dWorldStep (exact LCP); true: dWorldQuickStep.
quick_step_iterations: 40        # Iterations of dWorldQuickStep, 1..10000.
iterative_island_rows: 100       # With quick_step false: an island of at least this many rows and no
                                 # hook cable is stepped by dWorldQuickStep, the others by dWorldStep;
                                 # >= 0, 0 = all exact. A lying 20-link cable is 136 rows, a box 12.
                                 # (ODE's island threads are frame.threads of rotorwashd.yaml.)
erp: 0.2                         # Global error reduction parameter, 0..1.
cfm: 1.0e-9                      # Global constraint force mixing, >= 0.
contact_erp: 0.2                 # ERP of contacts, 0..1.
contact_cfm: 1.0e-7              # CFM of contacts, >= 0.
contact_surface_layer_m: 0.001   # Allowed penetration depth (m), >= 0.
contact_max_correcting_vel_m_s: 5.0  # Largest velocity contact correction may add (m/s), > 0.
bounce_velocity_m_s: 0.1         # Smallest impact speed that bounces (m/s), >= 0.
max_contacts_per_pair: 8         # Contact points per colliding geom pair, 1..32.
cable_link_contacts: 1           # Contact points of a pair with a cable link, 1..32 (at most the
                                 # above): 1 = the deeper end sphere of a lying link (2 touch when
                                 # it lies flat): a lying 20-link cable's LCP 136 rows, not 196.
flow_every_substep: false        # Sample the flow every sub-step instead of once per frame.
ground_shield_gap_m: 0.05        # Gap (m) below which a face resting on the surface is shielded, > 0.
pressure_gradient_force: true    # Froude-Krylov force rho V Du/Dt of the accelerating air on rigid bodies.
added_mass_coefficient: 0.5      # Added mass C_a rho V of rigid bodies, 0..5 (0.5: a sphere's exact value).
rest_speed_m_s: 0.05             # Speed below which a body may be at rest (m/s), > 0.
rest_angular_speed_rad_s: 0.1    # Angular speed below which a body may be at rest (rad/s), > 0.
rest_time_s: 0.5                 # Time below both before at_rest is reported (s), >= 0.
sleep_load_fraction: 0.01        # An object at rest sleeps (frozen, costs nothing) until a body's load
                                 # changes by more than this fraction of its weight, 0..1 (0: never).
sleep_safety_factor: 0.8         # A sleeper resting on the ground or deck alone stays asleep while its
                                 # load holds it with this safety factor against sliding, turning and
                                 # tipping (static equilibrium, Coulomb friction), 0..1 (0: off).
sleep_support_margin_m: 0.01     # Its support polygon (ground contact points) shrunk by this (m), 0..0.1.
max_speed_m_s: 150.0             # Guard: a faster body is reset (m/s), > 0.
max_angular_speed_rad_s: 1000.0  # Guard: a faster-spinning body is reset (rad/s), > 0.
max_consecutive_resets: 10       # Frames in a row a body may be reset before it is removed, >= 0.

# The landing surface: an infinite plane at deck_height_m, or a finite deck
# (a static box whose top is the surface) so that objects can fall off its
# edges, above a lower ground plane.
ground:
  deck_height_m: 0.0             # Height of the landing surface above the datum (m).
  finite_deck: false             # true: a finite rectangular deck with edges.
  deck_center_m: [0.0, 0.0]      # Deck centre (x, y), site frame (m).
  deck_size_m: [30.0, 20.0]      # Deck extent along x and y (m), > 0.
  deck_thickness_m: 1.0          # Thickness of the deck box (m), > 0.
  lower_ground: true             # With a finite deck: a ground plane below it.
  lower_ground_height_m: 0.0     # Its height (m), at or below the deck's underside.

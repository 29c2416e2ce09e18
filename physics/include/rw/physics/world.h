// The physics world: rigid objects and slung cables (ODE 0.16, double
// precision) loaded by the air of a rw::core::FlowField, resting on a static
// ground plane or a finite ship deck, stepped one solver frame (one blade
// passage) at a time with fixed ODE sub-steps inside the frame.
//
// Model / state split: each object's ObjectSpec (validated, immutable) and the
// WorldParams are the model; the ODE bodies, joints, rest timers and guards are
// the state, allocated when an object is added and reused every frame (Step's
// own code does not allocate unless an object is removed or an event is
// recorded; ODE's collision detection inside it allocates).
//
// Flow sampling. The flow field is evaluated ONCE PER FRAME, in one batch for
// every aerodynamic control point of every object (positions at the start of
// the frame), and the air velocity of each point is held over the frame's
// sub-steps; the body's own velocity is updated every sub-step, so the
// relative wind (and hence drag damping) is exact at sub-step resolution.
// Justification: the flow is the expensive part (every wake segment and its
// image at every control point), the wake itself only changes once per frame,
// and in a frame of 1/17 s a body moves by at most a few control-point
// spacings at the speeds the wash produces. WorldParams::flow_every_substep
// switches to one batch per sub-step.
//
// Aerodynamic loads: every face panel takes core::FacePanelCoefficients, flat
// sharp-edged faces (box faces, cylinder end caps) core::SharpEdgedFaceCoefficients
// (with the separated-flow suction), each scaled by its ground exposure (see
// WorldParams::ground_shield_gap_m); cable links take the cross-flow model;
// a plate (a thin box, PlateThinAxis) takes the flat-plate model of
// plate_loads.cc on its two large faces (physics/README.md, "Plates").
// Rigid bodies also take their buoyancy rho g V (the hydrostatic pressure,
// which the panel loads, referred to one static pressure, leave out): 21 %
// of the weight of a 1 kg, 1 x 2 x 3 ft box, < 2 % for most objects; and the
// rest of the undisturbed flow's pressure gradient, rho V Du/Dt
// (WorldParams::pressure_gradient_force), and an added mass C_a rho V
// (WorldParams::added_mass_coefficient).
//
// Thread safety: a World is not thread safe; distinct Worlds may be used from
// distinct threads (ODE is initialized once per process and per thread, and
// when the ODE build lacks ODE_EXT_mt_collisions, as Debian's does, collision
// detection is serialized across worlds by a process-wide mutex).
// Units SI, site frame (z up, gravity -z).
#ifndef RW_PHYSICS_WORLD_H_
#define RW_PHYSICS_WORLD_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "rw/core/aircraft_type.h"
#include "rw/core/flow_field.h"
#include "rw/core/status.h"
#include "rw/physics/object_spec.h"

namespace rw::physics {

// The landing surface: an infinite ground plane, or a finite deck (a static
// box whose top is the landing surface) above a lower ground plane, so that
// objects can fall off its edges.
struct GroundParams {
  double deck_height_m = 0.0;        // Height of the landing surface above the datum (m).
  bool finite_deck = false;          // true: the deck is a finite rectangle (edges), see below.
  Eigen::Vector2d deck_center_m{0.0, 0.0};  // Deck centre (x, y) in the site frame (m).
  Eigen::Vector2d deck_size_m{30.0, 20.0};  // Deck extent along site x and y (m).
  double deck_thickness_m = 1.0;     // Thickness of the deck box (m).
  bool lower_ground = true;          // With a finite deck: a ground plane below it.
  double lower_ground_height_m = 0.0;  // Height of that plane above the datum (m), below the deck.
};

// Solver and model parameters of a world, with defaults.
struct WorldParams {
  double gravity_m_s2 = 9.80665;     // Gravitational acceleration (m/s^2), acting along -z.
  double air_density_kg_m3 = 1.225;  // Air density (kg/m^3); see World::set_air_density.
  int substeps_per_frame = 12;       // Fixed ODE sub-steps per Step() (1/17.19 s / 12 = 4.8 ms for the UH-60A).
  bool quick_step = false;           // false: dWorldStep (exact LCP); true: dWorldQuickStep (iterative).
  int quick_step_iterations = 40;    // Iterations of dWorldQuickStep.
  // With quick_step false: an island (objects linked by this sub-step's
  // contacts, a cable with its joints) of at least this many constraint rows
  // and without a hook cable is stepped by dWorldQuickStep, the others by
  // dWorldStep; 0: every island by dWorldStep. dWorldStep's dense LCP grows
  // as the cube of an island's rows, QuickStep's iterations linearly: a
  // 20-link cable lying on the ground is 136 rows (19 x 4 joint rows + 20 x 3
  // contact rows), a box on the ground 12. A hook cable stays exact: the
  // weight it hangs by is passed link by link along the chain, which
  // QuickStep's iterations resolve slowly (40 iterations let a 10 ft cable
  // half lying on the ground settle 8.8 mm in 3 s, against 3.5 mm exact).
  int iterative_island_rows = 100;
  // Threads that step dWorldStep's islands at once (ODE's island thread
  // pool: solver_threads - 1 pool threads and the calling thread), 1..256;
  // islands share no body, so every count gives the same bits. The daemon
  // and rotorwash-sim keep 1: with ~4,400 small islands per sub-step the
  // pool's hand-offs cost more than the second core gives (BM_SiteWorld500,
  // 500 boxes + 10 cables, quiet machine: ODE 72 ms per frame on 1 thread,
  // 93 ms on 2).
  // dWorldQuickStep's islands are stepped by the calling thread alone.
  int solver_threads = 1;
  double erp = 0.2;                  // Global error reduction parameter (0..1).
  double cfm = 1e-9;                 // Global constraint force mixing (>= 0).
  double contact_erp = 0.2;          // ERP of contacts (0..1).
  double contact_cfm = 1e-7;         // CFM of contacts (>= 0).
  double contact_surface_layer_m = 0.001;       // Allowed penetration depth (m).
  double contact_max_correcting_vel_m_s = 5.0;  // Largest velocity (m/s) contact correction may add.
  double bounce_velocity_m_s = 0.1;  // Smallest impact speed (m/s) that bounces.
  int max_contacts_per_pair = 8;     // Contact points generated per colliding geom pair (1..32).
  // Contact points of a pair with a cable link in it (1..32, at most
  // max_contacts_per_pair). A link is a capsule: on a plane or a face ODE
  // gives one point per end sphere that touches, so 2 for a link lying flat.
  // 1 keeps the deepest end's: a lying cable is still held up at every link
  // (each link's lower end, and through the joints the next link's), with
  // 3 solver rows per link instead of 6 (a 20-link cable on the ground: 136
  // rows instead of 196, its dense LCP 2.9 x cheaper).
  int cable_link_contacts = 1;
  bool flow_every_substep = false;   // Sample the flow every sub-step instead of once per frame.
  // Ground shielding (m): the face of a body that rests on the landing
  // surface is not exposed to the wind (no flow gets under it). A panel whose
  // outward normal n points down and whose control point is a gap g above
  // the surface below it takes its aerodynamic load times
  // 1 - max(0, -n_z) max(0, 1 - g / ground_shield_gap_m): none when lying
  // flat on the surface, all of it from this gap up or when n is horizontal.
  // 5 cm: small against the objects' faces (flow cannot reach under a face
  // through a gap much thinner than the face is long), large against the
  // contact's compliance (mm), so a resting face is fully shielded. A
  // modelling choice, not a measured value: the Figure 10 outcome
  // (tests/physics/rotorwash_test.cc) is the same from 0.02 to 1 m.
  double ground_shield_gap_m = 0.05;
  // Pressure-gradient (Froude-Krylov) force of the undisturbed flow on rigid
  // bodies, rho V Du/Dt at the centre of volume: the air's own acceleration
  // (a tip vortex's low-pressure core passing over a box, the wall jet's
  // deceleration) pushes a body as it pushes the air it displaces. The panel
  // loads see only the relative wind and leave it out. Du/Dt from 7 extra
  // flow samples per body per batch (centre and +-h along x, y, z, h = half
  // the cube root of the volume) and the change of the centre sample between
  // batches. It matters for light bulky objects (a 1 kg, 1 x 2 x 3 ft box
  // displaces 0.2 kg of air) and not for dense ones; cables take none.
  bool pressure_gradient_force = true;
  // Added mass coefficient C_a of rigid bodies (Maxey & Riley 1983): a body
  // accelerating relative to the air drags C_a rho V of it along, so its
  // translational inertia is m + C_a rho V (the added mass has no weight),
  // and the air's own acceleration pushes it by C_a rho V Du/Dt on top of
  // the pressure-gradient force (that part needs pressure_gradient_force).
  // 0.5 is a sphere's exact potential-flow value; boxes and cylinders have
  // 0.5-1 depending on direction and ground proximity, and no rotational
  // added inertia is modelled: an approximation that matters for light
  // bulky objects only (0.1 kg on a 0.25 kg, 1 x 2 x 3 ft box). 0 disables.
  double added_mass_coefficient = 0.5;
  // The autorotative moment of a plate tumbling in a wind
  // (core::FlatPlateRotationalMoment, physics/README.md "Autorotation"):
  // false sets its autorotation tip-speed ratio to 0 and leaves the
  // rotational damping alone, so a plate's spin only decays. For tests that
  // isolate the mechanism; the model is the default.
  bool plate_autorotation = true;
  double rest_speed_m_s = 0.05;      // Speed (m/s) below which a body may be at rest.
  double rest_angular_speed_rad_s = 0.1;  // Angular speed (rad/s) below which a body may be at rest.
  double rest_time_s = 0.5;          // Time (s) below both thresholds before at_rest is reported.
  // Sleeping: an object at rest (at_rest, not on a hook) is frozen, its ODE
  // bodies disabled (no solver rows, contacts or sub-step loads), and its
  // pose and zero velocity held, until the aerodynamic load on one of its
  // bodies (force, or torque about its centre of mass) differs from the
  // load it fell asleep under by more than this fraction of the body's
  // weight (torque: times its reference length, a cable link's length), or
  // an awake body touches it, or an object within 1 cm of it (bounding
  // boxes) is removed. 0 disables sleeping.
  // 0.01: a 1 % change of a resting body's load moves it by less than the
  // contact's compliance unless it was within 1 % of sliding or tipping.
  double sleep_load_fraction = 0.01;
  // Resting on static ground (physics/src/sleep.cc, physics/README.md
  // "Sleeping"): a one-body rigid object whose contacts, over the frame it
  // fell asleep in, were all with the ground plane or the deck's top (none
  // with another object, none with a vertical face) stays asleep while its
  // current load holds it in static equilibrium with Coulomb friction, with
  // this safety factor s, instead of by the load-change rule above: net
  // normal force N = W - L_up > 0; horizontal force and yaw moment (about
  // the normal force's centre) with |F_h| / (s mu N) + |M_z| / (s mu N r)
  // <= 1, r a conservative lever arm (half the distance from that centre to
  // the nearest support point); and about every edge of its support polygon
  // an overturning moment at most s times the weight's restoring moment.
  // One that fails the check when it would fall asleep stays awake. W is
  // the weight less buoyancy, L_up the air's upward force. 0 turns the
  // check off: every sleeper keeps the load-change rule. In [0, 1].
  // 0.8: the flow is sampled once a frame and a sleeper checked once a
  // frame, so a load that grows within a frame is seen a frame late; it
  // wakes at 80 % of the load that moves it, so only a load rising by a
  // quarter within 1/17 s could move it unseen.
  double sleep_safety_factor = 0.8;
  // The support polygon (the convex hull of the ground contact points of
  // the frame the object fell asleep in) is shrunk by this (m) on every
  // side before the moment check; an object whose centre of mass is not
  // above the shrunk polygon keeps the load-change rule. In [0, 0.1].
  // 0.01: ODE puts a face's contact points at its corners, where a real
  // edge is rounded and the soft contact sinks; 1 cm is 2.7 % of a 0.75 m
  // box's half width.
  double sleep_support_margin_m = 0.01;
  double max_speed_m_s = kDefaultMaxObjectSpeed;  // Speed bound (m/s) of the guard.
  double max_angular_speed_rad_s = 1000.0;        // Angular speed bound (rad/s) of the guard.
  int max_consecutive_resets = 10;   // Frames in a row an object may be reset before it is removed.
  GroundParams ground;               // The landing surface.
};

// Returns OK if every parameter is finite and in range, otherwise an error
// naming the field.
core::Status ValidateWorldParams(const WorldParams& params);

// A handle to an object of a world: slot index plus generation. Generation 0
// is the null handle; a handle to a removed object never matches a new one.
struct ObjectHandle {
  uint32_t index = 0;       // Slot index.
  uint32_t generation = 0;  // Slot generation (0: null).
  // Returns true unless this is the null handle.
  bool valid() const { return generation != 0; }
  // Returns true if both handles name the same object.
  bool operator==(const ObjectHandle&) const = default;
};

// The published state of one object (ICD ObjectPose without keys and frame).
// For a cable: the free-end node and the last link's orientation and velocity.
struct ObjectPose {
  Eigen::Vector3d position{0.0, 0.0, 0.0};             // Centre of mass (m, site frame).
  Eigen::Quaterniond orientation{1.0, 0.0, 0.0, 0.0};  // Body to site.
  Eigen::Vector3d velocity{0.0, 0.0, 0.0};             // Velocity of the centre of mass (m/s).
  Eigen::Vector3d angular_velocity{0.0, 0.0, 0.0};     // Angular velocity (rad/s, site frame).
  bool at_rest = false;  // True after rest_time_s below the rest thresholds.
};

// Something the caller should know about (an object reset or removed by the
// guard, a non-finite flow sample ...), drained with World::DrainEvents.
struct PhysicsEvent {
  std::string object_id;  // The object concerned.
  std::string message;    // What happened and why.
};

// A saved world state (positions, velocities, rest timers, hooks, the last
// air sample of each body's pressure-gradient force, time), for replay,
// rollback and benchmark resets. Valid for the object set it was saved with.
struct WorldSnapshot {
  double time_s = 0.0;                 // Simulated time (s).
  long long frames = 0;                // Frames stepped.
  std::vector<uint32_t> generations;   // Generation of every slot (0: free).
  std::vector<double> data;            // Body and object state, packed.
  unsigned long quick_step_seed = 0;   // The seed of QuickStep's constraint reordering.
};

// Returns the hook point (m, site frame) of an aircraft of a type at a pose:
// position + orientation * hook_offset_m.
Eigen::Vector3d HookPosition(const core::AircraftType& type, const Eigen::Vector3d& position,
                             const Eigen::Quaterniond& orientation);

// What the last Step asked of ODE's solver, summed over its sub-steps: a
// deterministic proxy of its cost (wall time varies with the machine's load).
// An island is a set of awake objects linked by contacts (a cable is one
// island with its links' joints); dWorldStep solves each island's LCP as one
// dense system, whose factorization grows as the cube of its rows.
struct WorldStepStats {
  long long rows = 0;          // Constraint rows of the awake islands (joints + contacts).
  double rows_cubed = 0.0;     // Sum over islands of rows^3 (the dense LCP's work).
  long long contacts = 0;      // Contact joints created.
  long long islands = 0;       // Islands with at least one row.
  long long iterative_islands = 0;  // Of them, stepped by dWorldQuickStep (WorldParams::iterative_island_rows).
  long long iterative_rows = 0;     // Their rows (in rows, not in rows_cubed).
  int largest_island_rows = 0; // Rows of the largest island of any sub-step.
  int awake_objects = 0;       // Objects awake at the end of the frame.
};

class WorldImpl;

// A world of objects. See the file comment.
class World {
 public:
  // Creates a world, or returns the error of ValidateWorldParams.
  static core::Result<std::unique_ptr<World>> Create(const WorldParams& params);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Adds an object (validated here); returns its handle (never null), or an
  // error if the spec is invalid, its id is already in use or a cable's top
  // is not above the landing surface. A cable attached to an aircraft hangs
  // from that aircraft's hook as last set by SetHook (or from
  // initial_position if the hook was never set).
  core::Result<ObjectHandle> AddObject(const ObjectSpec& spec);
  // Removes an object; returns false if the handle is stale or null.
  bool RemoveObject(ObjectHandle handle);
  // Returns the handle of the object with this id, or the null handle.
  ObjectHandle Find(std::string_view object_id) const;
  // Appends the handles of all live objects, in slot order, to *out (cleared first).
  void Handles(std::vector<ObjectHandle>* out) const;
  // Returns the number of live objects.
  int object_count() const;
  // Returns the spec of an object, or nullptr for a stale handle.
  const ObjectSpec* Spec(ObjectHandle handle) const;
  // Writes the pose of an object; returns false for a stale handle.
  bool Pose(ObjectHandle handle, ObjectPose* pose) const;
  // Writes the nodes of a cable (m, site frame), from the hook to the free
  // end (cable_segments + 1 columns, resized if needed); returns false if the
  // handle is stale or not a cable.
  bool CableNodes(ObjectHandle handle, Eigen::Matrix3Xd* nodes) const;

  // Sets the hook point (m) and its velocity (m/s) of an aircraft for the
  // next frame: every cable attached to aircraft_id follows it, moving with
  // that velocity within the frame.
  void SetHook(std::string_view aircraft_id, const Eigen::Vector3d& position,
               const Eigen::Vector3d& velocity);
  // Sets the air density (kg/m^3), and with it the added mass of every
  // rigid body (see WorldParams::added_mass_coefficient). REQUIRES: finite
  // and > 0.
  void set_air_density(double rho_kg_m3);

  // Advances the world by one solver frame of dt_frame seconds in
  // params.substeps_per_frame fixed sub-steps, with the air from flow (see
  // the file comment for when it is sampled). Guards: an object whose air
  // samples are not finite gets no aerodynamic load that frame; an object
  // whose state becomes non-finite or exceeds the speed bounds is reset to
  // its state at the start of the frame (velocity included), and removed
  // after max_consecutive_resets frames in a row; each case records one event.
  // cancel (if set) is asked before every sub-step: when it returns true the
  // step stops there and returns false, leaving the frame half done (some
  // sub-steps taken, the frame's time and counters not advanced): the world
  // is then only fit to be destroyed (a daemon shutting down). Returns true
  // when the whole frame was stepped.
  // REQUIRES: dt_frame finite and > 0.
  bool Step(core::FlowField& flow, double dt_frame, const std::function<bool()>& cancel = {});

  // Moves all recorded events to *out (appended) and clears them.
  void DrainEvents(std::vector<PhysicsEvent>* out);

  // Saves the state of every object into *snapshot.
  void SaveState(WorldSnapshot* snapshot) const;
  // Restores a state saved from this world with the same live objects;
  // returns an error, changing nothing, if the object set differs. Every replay
  // from a restored snapshot is bit-identical; compared with the run that
  // was never interrupted it agrees to round-off (ODE renormalizes the
  // quaternions it is given).
  core::Status RestoreState(const WorldSnapshot& snapshot);

  // Returns the simulated time (s).
  double time_s() const;
  // Returns the number of frames stepped.
  long long frames() const;
  // Returns the number of aerodynamic control points (flow samples per batch).
  int control_point_count() const;
  // Number of objects asleep (WorldParams::sleep_load_fraction).
  int asleep_count() const;
  // Returns the solver work of the last Step (see WorldStepStats).
  const WorldStepStats& last_step_stats() const;
  // Returns the parameters.
  const WorldParams& params() const;

 private:
  explicit World(std::unique_ptr<WorldImpl> impl);
  std::unique_ptr<WorldImpl> impl_;
};

}  // namespace rw::physics

#endif  // RW_PHYSICS_WORLD_H_

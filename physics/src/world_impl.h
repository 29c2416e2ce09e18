// The private state and internal types of rw::physics::World, shared by the
// files that implement it (one job each):
//   ode_glue.cc       ODE initialization, collision serialization, conversions
//   panels.cc         the aerodynamic control points of the rigid shapes
//   rigid_body.cc     rigid bodies: ODE body, mass, geometry, panels
//   cable.cc          cables: links, joints, the aircraft hook
//   object_slots.cc   adding and removing objects (generational slots)
//   flow_sampling.cc  the per-frame flow batch and the pressure-gradient force
//   aero_loads.cc     aerodynamic loads and buoyancy
//   plate_loads.cc    the aerodynamic load of a plate's control points
//   sleep.cc          freezing objects at rest under a steady load, and waking them
//   guards.cc         resets and removal of objects whose state goes bad
//   contacts.cc       contact generation (ODE near callback)
//   world.cc          the ground, stepping and the World facade
//   world_snapshot.cc SaveState / RestoreState
//   world_params.cc   ValidateWorldParams
//   world_stats.cc    the solver-work counts (WorldStepStats) and the islands
//   solver.cc         one sub-step's solve: dWorldStep and dWorldQuickStep by island
// Not thread safe, like World.
#ifndef RW_PHYSICS_SRC_WORLD_IMPL_H_
#define RW_PHYSICS_SRC_WORLD_IMPL_H_

#include <ode/ode.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "ode_glue.h"
#include "panels.h"
#include "rw/core/aero_coefficients.h"
#include "rw/core/flow_field.h"
#include "rw/physics/object_spec.h"
#include "rw/physics/world.h"

namespace rw::physics {

// Contact points per colliding geom pair at the most (the contact buffer).
inline constexpr int kMaxContacts = 32;

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// One body's state (site frame): position, velocity, angular velocity, orientation.
struct BodyState {
  Vector3d p, v, w;
  Quaterniond q;
};

// The aerodynamic load of one control point (site frame): the force at
// point, plus a pure torque for table-driven bodies. active: false when the
// relative wind is negligible (no load).
struct ElementLoad {
  bool active = false;
  bool has_torque = false;
  Vector3d point{0, 0, 0};
  Vector3d force{0, 0, 0};
  Vector3d torque{0, 0, 0};
};

// The net load (force, then torque about the centre of mass; site frame) of
// one body.
using Wrench = Eigen::Matrix<double, 6, 1>;

// One slot of the world: an object's spec (its model, fixed once added) and
// its ODE bodies and per-frame state.
struct Object {
  ObjectSpec spec;
  uint32_t generation = 1;
  bool live = false;
  std::vector<dBodyID> bodies;
  std::vector<dGeomID> geoms;
  std::vector<dJointID> joints;
  dBodyID hook = nullptr;          // Kinematic hook body (attached cable).
  // An attached cable built before its hook was known (at initial_position)
  // is moved whole to the hook by the first SetHook, not yanked there.
  bool hook_placed = true;
  std::vector<AeroElement> elements;
  std::vector<BodyState> last_good;  // State at the start of the frame.
  core::NewtonianBlendModel aero_model;  // The panel and cable-link coefficient model.
  double ref_length = 0.0;
  double volume = 0.0;               // Displaced air volume (m^3) of a rigid body; 0 for a cable.
  double link_length = 0.0;          // Cable link length (m).
  int point_offset = 0;              // First column in the point batch.
  // Pressure-gradient force of the undisturbed flow (see
  // WorldParams::pressure_gradient_force): 7 probes (centre, then +-h along
  // site x, y, z) from column probe_offset of the batch; -1: none.
  int probe_offset = -1;
  double probe_h = 0.0;               // Probe offset h (m).
  Vector3d probe_u{0, 0, 0};          // Air velocity at the centre at the last sample (m/s).
  Vector3d probe_x{0, 0, 0};          // Position of the centre at that sample (m).
  double probe_t = 0.0;               // Time of that sample (s).
  bool probe_valid = false;           // probe_u / probe_x / probe_t hold a sample.
  Vector3d fluid_force{0, 0, 0};      // rho V Du/Dt (N, site frame), held between samples.
  double rest_timer = 0.0;
  bool at_rest = false;
  // Asleep (sleep.cc): at rest, its ODE bodies disabled, until an awake
  // body touches it, or its load no longer holds it on its support
  // (on_ground, below), or (the others) the load changes by more than
  // WorldParams::sleep_load_fraction of its weight from sleep_load (per body).
  bool asleep = false;
  std::vector<Wrench> sleep_load;
  // Body positions at the end of the last frame the object was not still:
  // an object that creeps (moves more than a tenth of rest_speed_m_s times
  // its time at rest) does not fall asleep.
  std::vector<Vector3d> rest_anchor;
  // Time (s) awake since it was last woken: it may fall asleep again only
  // after rest_time_s awake, so that a body the new load starts moving
  // slowly is not frozen before it reaches the rest speed.
  double awake_timer = 0.0;
  // This frame's contacts (contacts.cc), cleared at the start of every frame:
  // the points of the contacts with static geometry whose normal is
  // vertical, and whether any other contact (another object, a vertical
  // face) touched it.
  std::vector<Vector3d> ground_points;
  bool touched_other = false;
  // Resting on static ground (sleep.cc, WorldParams::sleep_safety_factor):
  // set when it fell asleep with the support polygon of that frame's ground
  // points (convex hull, counter-clockwise, site x-y) at height support_z;
  // a sleeper without it keeps the load-change rule.
  bool on_ground = false;
  std::vector<Eigen::Vector2d> support;
  double support_z = 0.0;
  bool aero_ok = true;               // Air samples finite this frame.
  bool reset_this_frame = false;
  bool remove_pending = false;
  int consecutive_resets = 0;
};

// An aircraft's hook point (m) and its velocity (m/s), as last set by SetHook.
struct Hook {
  Vector3d position{0, 0, 0};
  Vector3d velocity{0, 0, 0};
};

// Formats a number for messages.
std::string Num(double v);

// The state behind World (see world.h); the World facade (world.cc) reads
// its public members directly.
class WorldImpl {
 public:
  explicit WorldImpl(const WorldParams& p);
  ~WorldImpl();

  // object_slots.cc
  core::Result<ObjectHandle> Add(const ObjectSpec& spec);
  bool Remove(ObjectHandle h);
  Object* Get(ObjectHandle h) {
    if (!h.valid() || h.index >= objects_.size()) return nullptr;
    Object& o = objects_[h.index];
    return (o.live && o.generation == h.generation) ? &o : nullptr;
  }
  const Object* Get(ObjectHandle h) const { return const_cast<WorldImpl*>(this)->Get(h); }
  ObjectHandle Find(std::string_view id) const {
    for (uint32_t i = 0; i < objects_.size(); ++i) {
      if (objects_[i].live && objects_[i].spec.object_id == id) {
        return ObjectHandle{i, objects_[i].generation};
      }
    }
    return ObjectHandle{};
  }
  // world.cc
  bool Step(core::FlowField& flow, double dt, const std::function<bool()>& cancel);
  bool Pose(const Object& o, ObjectPose* pose) const;
  // cable.cc
  void SetHook(std::string_view id, const Vector3d& p, const Vector3d& v);
  void CableNodes(const Object& o, Eigen::Matrix3Xd* nodes) const;
  // world_snapshot.cc
  void Save(WorldSnapshot* s) const;
  core::Status Restore(const WorldSnapshot& s);
  // rigid_body.cc
  void SetAirDensity(double rho);

  WorldParams params_;
  double rho_;
  double time_s_ = 0.0;
  long long frames_ = 0;
  std::vector<Object> objects_;
  std::map<std::string, Hook, std::less<>> hooks_;
  std::vector<PhysicsEvent> events_;
  Eigen::Matrix3Xd points_;  // Control points, site frame (m).
  Eigen::Matrix3Xd air_;     // Air velocity at them (m/s).
  int point_count_ = 0;
  bool batch_stale_ = false;  // points_ / air_ not yet resized to point_count_ (Relayout).
  std::vector<Wrench> load_scratch_;  // CheckSleeper's loads of one object (sleep.cc).
  std::vector<BodyState> sleep_scratch_;  // Sleep's saved velocities of one object (sleep.cc).
  WorldStepStats stats_;              // Of the last Step (world_stats.cc).

 private:
  void BuildRigid(Object& o);                       // rigid_body.cc
  void BuildCable(Object& o, const Vector3d& top);  // cable.cc
  // flow_sampling.cc
  void Relayout();
  void SamplePoints();
  void SampleFlow(core::FlowField& flow, double t);
  void UpdateFluidForce(Object& o, double t);
  // aero_loads.cc
  void ApplyAero(Object& o);
  ElementLoad AeroElementLoad(const Object& o, size_t k) const;
  void ApplyBuoyancy(Object& o);
  // plate_loads.cc: the load of plate element e of body b (rotation r) in
  // the relative wind rel (m/s, non-zero); load->point is set (the control
  // point, site frame) and load->force / torque are written.
  void PlateElementLoad(const Object& o, const AeroElement& e, dBodyID b, const Matrix3d& r,
                        const Vector3d& rel, ElementLoad* load) const;
  // Returns a rigid body's translational inertia (kg): its mass plus the
  // added mass C_a rho V (WorldParams::added_mass_coefficient), which has
  // no weight (ApplyBuoyancy cancels gravity's pull on it); the inertia
  // tensor stays the body's own. REQUIRES: o.volume set.
  double InertialMass(const Object& o) const {
    return o.spec.mass_kg + params_.added_mass_coefficient * rho_ * o.volume;
  }
  // Returns the height (m) of the landing surface below p (world.cc).
  double SurfaceHeightBelow(const Vector3d& p) const;
  double GroundExposure(const Vector3d& n, const Vector3d& p) const;  // aero_loads.cc
  // sleep.cc
  void BodyLoads(const Object& o, std::vector<Wrench>* loads) const;
  bool MaySleep(const Object& o) const;
  // Puts o to sleep (MaySleep true), unless it rests on static ground
  // (RecordSupport) and its load fails the equilibrium check.
  void Sleep(Object& o);
  // Sets o.on_ground and o.support from this frame's contacts.
  void RecordSupport(Object& o) const;
  // Returns true if body load w (BodyLoads) holds o, resting on its
  // support, in static equilibrium with the safety factor and margin.
  bool HeldOnGround(const Object& o, const Wrench& w) const;
  void Wake(Object& o);
  // Returns true if a geom of o's axis-aligned bounding box comes within
  // margin (m) of one of boxes (ODE AABB order: min x, max x, min y, ...).
  bool TouchesBoxes(const Object& o, const std::vector<std::array<dReal, 6>>& boxes,
                    double margin) const;
  void CheckSleeper(Object& o);
  // guards.cc
  void Guard(Object& o);
  void SaveGood(Object& o);
  void RestoreGood(Object& o);
  void Destroy(Object& o);  // object_slots.cc
  void Event(const Object& o, std::string message) {
    events_.push_back(PhysicsEvent{o.spec.object_id, std::move(message)});
  }
  static void NearCallback(void* data, dGeomID g1, dGeomID g2);  // contacts.cc
  // world_stats.cc: records count contacts of rows_each rows between the
  // geoms tagged t1 and t2 (0: ground); CountIslands adds this sub-step's
  // islands to stats_, marks the objects of islands of at least
  // WorldParams::iterative_island_rows rows in iterative_ (any_iterative_:
  // one or more) and clears the record.
  void LogContacts(uintptr_t t1, uintptr_t t2, int count, int rows_each);
  void CountIslands();
  // solver.cc: one sub-step of h seconds (after CountIslands).
  void Solve(double h);
  void QuickStep(double h);  // dWorldQuickStep on one thread.
  // Enables (or disables) the ODE bodies of every awake object whose
  // iterative_ mark is iterative, and their hooks; the others are left.
  void SetAwakeEnabled(bool iterative, bool enabled);
  struct ContactLog {
    uintptr_t t1, t2;
    int count, rows;
  };
  std::vector<ContactLog> contact_log_;     // This sub-step's contacts (capacity kept).
  std::vector<uint32_t> island_parent_;     // Union-find over object slots.
  std::vector<long long> island_rows_;
  std::vector<char> iterative_;             // Per object slot: its island is stepped by QuickStep.
  std::vector<char> island_hooked_;         // Per island root: a hook cable is in it.
  bool any_iterative_ = false;
  // The seed of QuickStep's random constraint reordering (ODE's global
  // dRand seed, swapped in for this world's steps; see solver.cc).
  unsigned long quick_step_seed_ = 0;

  dWorldID world_ = nullptr;
  // dWorldStep's threading (ODE's built-in multi-threaded implementation
  // served by pool_ when solver_threads > 1) and QuickStep's (self-threaded).
  dThreadingImplementationID threading_ = nullptr;
  dThreadingThreadPoolID pool_ = nullptr;
  dThreadingImplementationID quick_threading_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dContact contact_buf_[kMaxContacts];
};

}  // namespace rw::physics

#endif  // RW_PHYSICS_SRC_WORLD_IMPL_H_

// The World facade, the ground, and stepping: one solver frame of fixed ODE
// sub-steps (see world.h); the jobs it calls live in the files listed in
// world_impl.h.
#include "rw/physics/world.h"

#include <ode/ode.h>

#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include "world_impl.h"

namespace rw::physics {

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

WorldImpl::WorldImpl(const WorldParams& p) : params_(p), rho_(p.air_density_kg_m3) {
  EnsureOdeForThisThread();
  world_ = dWorldCreate();
  // ODE's default step threading implementation is one process-wide
  // object; a world of its own keeps worlds on different threads apart.
  // With solver_threads > 1 ODE's pool steps dWorldStep's islands at once
  // (solver.cc switches to quick_threading_ for QuickStep).
  quick_threading_ = dThreadingAllocateSelfThreadedImplementation();
  if (p.solver_threads > 1) {
    threading_ = dThreadingAllocateMultiThreadedImplementation();
    pool_ = dThreadingAllocateThreadPool(static_cast<unsigned>(p.solver_threads - 1), 0,
                                         dAllocateFlagBasicData, nullptr);
    dThreadingThreadPoolServeMultiThreadedImplementation(pool_, threading_);
    dWorldSetStepIslandsProcessingMaxThreadCount(world_, static_cast<unsigned>(p.solver_threads));
  } else {
    threading_ = dThreadingAllocateSelfThreadedImplementation();
  }
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  space_ = dHashSpaceCreate(nullptr);
  contacts_ = dJointGroupCreate(0);
  dWorldSetGravity(world_, 0, 0, -p.gravity_m_s2);
  dWorldSetERP(world_, p.erp);
  dWorldSetCFM(world_, p.cfm);
  dWorldSetQuickStepNumIterations(world_, p.quick_step_iterations);
  dWorldSetContactSurfaceLayer(world_, p.contact_surface_layer_m);
  dWorldSetContactMaxCorrectingVel(world_, p.contact_max_correcting_vel_m_s);
  dWorldSetAutoDisableFlag(world_, 0);  // Objects are put to sleep by sleep.cc, not by ODE.
  const GroundParams& g = p.ground;
  if (g.finite_deck) {
    dGeomID deck = dCreateBox(space_, g.deck_size_m.x(), g.deck_size_m.y(), g.deck_thickness_m);
    dGeomSetPosition(deck, g.deck_center_m.x(), g.deck_center_m.y(),
                     g.deck_height_m - 0.5 * g.deck_thickness_m);
    dGeomSetData(deck, nullptr);
    if (g.lower_ground) {
      dGeomID plane = dCreatePlane(space_, 0, 0, 1, g.lower_ground_height_m);
      dGeomSetData(plane, nullptr);
    }
  } else {
    dGeomID plane = dCreatePlane(space_, 0, 0, 1, g.deck_height_m);
    dGeomSetData(plane, nullptr);
  }
}

WorldImpl::~WorldImpl() {
  EnsureOdeForThisThread();
  dJointGroupDestroy(contacts_);
  dSpaceDestroy(space_);  // Destroys the geoms it holds.
  dWorldDestroy(world_);  // Destroys bodies and joints.
  if (pool_ != nullptr) {
    dThreadingImplementationShutdownProcessing(threading_);
    dThreadingFreeThreadPool(pool_);  // Waits for its threads to leave.
  }
  dThreadingFreeImplementation(threading_);
  dThreadingFreeImplementation(quick_threading_);
}

double WorldImpl::SurfaceHeightBelow(const Vector3d& p) const {
  const GroundParams& g = params_.ground;
  if (!g.finite_deck) return g.deck_height_m;
  const Eigen::Vector2d rel = p.head<2>() - g.deck_center_m;
  if (std::abs(rel.x()) <= 0.5 * g.deck_size_m.x() && std::abs(rel.y()) <= 0.5 * g.deck_size_m.y()) {
    return g.deck_height_m;
  }
  return g.lower_ground ? g.lower_ground_height_m : -std::numeric_limits<double>::infinity();
}

bool WorldImpl::Step(core::FlowField& flow, double dt, const std::function<bool()>& cancel) {
  assert(std::isfinite(dt) && dt > 0.0);
  EnsureOdeForThisThread();
  const int n = params_.substeps_per_frame;
  const double h = dt / n;
  stats_ = WorldStepStats{};
  for (Object& o : objects_) {
    if (!o.live) continue;
    o.reset_this_frame = false;
    o.ground_points.clear();
    o.touched_other = false;
    SaveGood(o);
  }
  SampleFlow(flow, time_s_);
  for (Object& o : objects_) {
    if (o.live) CheckSleeper(o);
  }
  for (int s = 0; s < n; ++s) {
    if (cancel && cancel()) return false;
    if (s > 0 && params_.flow_every_substep) {
      SampleFlow(flow, time_s_ + s * h);
      for (Object& o : objects_) {
        if (o.live) CheckSleeper(o);
      }
    }
    const double t_in = s * h;
    // Contacts first: an awake body touching a sleeping one wakes it
    // (NearCallback) before the loads of this sub-step are applied.
    CollideSpace(space_, this, &NearCallback);
    CountIslands();
    for (Object& o : objects_) {
      if (!o.live || o.remove_pending || o.asleep) continue;
      ApplyAero(o);
      ApplyBuoyancy(o);
      if (o.hook != nullptr) {
        auto it = hooks_.find(o.spec.attached_to);
        if (it != hooks_.end()) {
          const Vector3d p = it->second.position + t_in * it->second.velocity;
          dBodySetPosition(o.hook, p.x(), p.y(), p.z());
        }
      }
    }
    Solve(h);
    dJointGroupEmpty(contacts_);
    for (Object& o : objects_) {
      if (o.live && !o.remove_pending && !o.asleep) Guard(o);
    }
  }
  bool removed = false;
  for (Object& o : objects_) {
    if (!o.live) continue;
    if (o.remove_pending) {
      Destroy(o);
      removed = true;
      continue;
    }
    if (!o.reset_this_frame) o.consecutive_resets = 0;
    bool still = true;
    for (dBodyID b : o.bodies) {
      if (ToVec(dBodyGetLinearVel(b)).norm() > params_.rest_speed_m_s ||
          ToVec(dBodyGetAngularVel(b)).norm() > params_.rest_angular_speed_rad_s) {
        still = false;
      }
    }
    o.rest_timer = still ? o.rest_timer + dt : 0.0;
    if (!o.asleep) o.awake_timer += dt;
    o.at_rest = o.rest_timer >= params_.rest_time_s;
    if (!still) {
      o.rest_anchor.resize(o.bodies.size());
      for (size_t i = 0; i < o.bodies.size(); ++i) {
        o.rest_anchor[i] = ToVec(dBodyGetPosition(o.bodies[i]));
      }
    }
    if (MaySleep(o)) Sleep(o);
    if (!o.asleep) ++stats_.awake_objects;
  }
  if (removed) Relayout();
  time_s_ += dt;
  ++frames_;
  return true;
}

bool WorldImpl::Pose(const Object& o, ObjectPose* pose) const {
  dBodyID b = o.bodies.back();
  pose->orientation = BodyQuat(b);
  pose->velocity = ToVec(dBodyGetLinearVel(b));
  pose->angular_velocity = ToVec(dBodyGetAngularVel(b));
  if (o.spec.shape == ShapeKind::kCable) {
    dVector3 p;
    dBodyGetRelPointPos(b, 0, 0, 0.5 * o.link_length, p);
    pose->position = ToVec(p);
  } else {
    pose->position = ToVec(dBodyGetPosition(b));
  }
  pose->at_rest = o.at_rest;
  return true;
}

Eigen::Vector3d HookPosition(const core::AircraftType& type, const Eigen::Vector3d& position,
                             const Eigen::Quaterniond& orientation) {
  return position + orientation * type.hook_offset_m;
}

World::World(std::unique_ptr<WorldImpl> impl) : impl_(std::move(impl)) {}
World::~World() = default;

core::Result<std::unique_ptr<World>> World::Create(const WorldParams& params) {
  if (core::Status s = ValidateWorldParams(params); !s.ok()) return s;
  return std::unique_ptr<World>(new World(std::make_unique<WorldImpl>(params)));
}

core::Result<ObjectHandle> World::AddObject(const ObjectSpec& spec) { return impl_->Add(spec); }
bool World::RemoveObject(ObjectHandle handle) { return impl_->Remove(handle); }
ObjectHandle World::Find(std::string_view object_id) const { return impl_->Find(object_id); }
void World::Handles(std::vector<ObjectHandle>* out) const {
  out->clear();
  for (uint32_t i = 0; i < impl_->objects_.size(); ++i) {
    if (impl_->objects_[i].live) out->push_back(ObjectHandle{i, impl_->objects_[i].generation});
  }
}
int World::object_count() const {
  int n = 0;
  for (const Object& o : impl_->objects_) n += o.live ? 1 : 0;
  return n;
}
const ObjectSpec* World::Spec(ObjectHandle handle) const {
  const Object* o = impl_->Get(handle);
  return o != nullptr ? &o->spec : nullptr;
}
bool World::Pose(ObjectHandle handle, ObjectPose* pose) const {
  const Object* o = impl_->Get(handle);
  return o != nullptr && impl_->Pose(*o, pose);
}
bool World::CableNodes(ObjectHandle handle, Eigen::Matrix3Xd* nodes) const {
  const Object* o = impl_->Get(handle);
  if (o == nullptr || o->spec.shape != ShapeKind::kCable) return false;
  impl_->CableNodes(*o, nodes);
  return true;
}
void World::SetHook(std::string_view aircraft_id, const Eigen::Vector3d& position,
                    const Eigen::Vector3d& velocity) {
  impl_->SetHook(aircraft_id, position, velocity);
}
void World::set_air_density(double rho_kg_m3) {
  assert(std::isfinite(rho_kg_m3) && rho_kg_m3 > 0.0);
  impl_->SetAirDensity(rho_kg_m3);
}
bool World::Step(core::FlowField& flow, double dt_frame, const std::function<bool()>& cancel) {
  return impl_->Step(flow, dt_frame, cancel);
}
void World::DrainEvents(std::vector<PhysicsEvent>* out) {
  for (PhysicsEvent& e : impl_->events_) out->push_back(std::move(e));
  impl_->events_.clear();
}
void World::SaveState(WorldSnapshot* snapshot) const { impl_->Save(snapshot); }
core::Status World::RestoreState(const WorldSnapshot& snapshot) { return impl_->Restore(snapshot); }
double World::time_s() const { return impl_->time_s_; }
long long World::frames() const { return impl_->frames_; }
int World::control_point_count() const { return impl_->point_count_; }
int World::asleep_count() const {
  int n = 0;
  for (const Object& o : impl_->objects_) n += (o.live && o.asleep) ? 1 : 0;
  return n;
}
const WorldParams& World::params() const { return impl_->params_; }
const WorldStepStats& World::last_step_stats() const { return impl_->stats_; }

}  // namespace rw::physics

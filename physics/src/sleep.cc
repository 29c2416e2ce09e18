// Sleeping: an object at rest whose load does not change is frozen (its ODE
// bodies disabled, so the solver, the contacts and the aerodynamic loads of
// its sub-steps cost nothing) until its load changes by more than
// WorldParams::sleep_load_fraction of its weight, or an awake body touches it.
#include "world_impl.h"

#include <cmath>

namespace rw::physics {

void WorldImpl::BodyLoads(const Object& o, std::vector<Wrench>* loads) const {
  loads->assign(o.bodies.size(), Wrench::Zero());
  for (size_t k = 0; k < o.elements.size(); ++k) {
    const ElementLoad l = AeroElementLoad(o, k);
    if (!l.active) continue;
    const int b = o.elements[k].body;
    const Vector3d com = ToVec(dBodyGetPosition(o.bodies[b]));
    (*loads)[b].head<3>() += l.force;
    (*loads)[b].tail<3>() += (l.point - com).cross(l.force) + l.torque;
  }
  // The pressure-gradient force changes with the flow; buoyancy's constant
  // part does not.
  if (o.volume > 0.0) {
    (*loads)[0].head<3>() += (1.0 + params_.added_mass_coefficient) * o.fluid_force;
  }
}

bool WorldImpl::MaySleep(const Object& o) const {
  if (!o.at_rest || o.asleep || o.hook != nullptr || !o.aero_ok || o.remove_pending ||
      params_.sleep_load_fraction <= 0.0) {
    return false;
  }
  if (o.awake_timer < params_.rest_time_s) return false;
  if (o.rest_anchor.size() != o.bodies.size()) return true;  // Still since it was added.
  const double creep = 0.1 * params_.rest_speed_m_s * o.rest_timer;
  for (size_t i = 0; i < o.bodies.size(); ++i) {
    if (!((ToVec(dBodyGetPosition(o.bodies[i])) - o.rest_anchor[i]).norm() <= creep)) return false;
  }
  return true;
}

bool WorldImpl::TouchesBoxes(const Object& o, const std::vector<std::array<dReal, 6>>& boxes,
                             double margin) const {
  for (dGeomID g : o.geoms) {
    dReal a[6];
    dGeomGetAABB(g, a);
    for (const auto& b : boxes) {
      if (a[0] <= b[1] + margin && b[0] <= a[1] + margin && a[2] <= b[3] + margin &&
          b[2] <= a[3] + margin && a[4] <= b[5] + margin && b[4] <= a[5] + margin) {
        return true;
      }
    }
  }
  return false;
}

void WorldImpl::Sleep(Object& o) {
  for (dBodyID b : o.bodies) {
    dBodySetLinearVel(b, 0, 0, 0);
    dBodySetAngularVel(b, 0, 0, 0);
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
    dBodyDisable(b);
  }
  BodyLoads(o, &o.sleep_load);
  o.asleep = true;
}

void WorldImpl::Wake(Object& o) {
  if (!o.asleep) return;
  o.asleep = false;
  o.awake_timer = 0.0;
  for (dBodyID b : o.bodies) dBodyEnable(b);
  // at_rest and the rest timer stay (the pose is what it was); it may sleep
  // again, with the new load as reference, after rest_time_s awake.
}

void WorldImpl::CheckSleeper(Object& o) {
  if (!o.asleep || !o.aero_ok) return;
  std::vector<Wrench>& now = load_scratch_;  // Kept: no allocation per frame.
  BodyLoads(o, &now);
  const double g = params_.gravity_m_s2;
  const double body_weight = o.spec.mass_kg * g / static_cast<double>(o.bodies.size());
  const double length = o.spec.shape == ShapeKind::kCable ? o.link_length : o.ref_length;
  const double f_max = params_.sleep_load_fraction * body_weight;
  const double t_max = f_max * length;
  for (size_t b = 0; b < o.bodies.size(); ++b) {
    const Wrench d = now[b] - o.sleep_load[b];
    if (!(d.head<3>().norm() <= f_max) || !(d.tail<3>().norm() <= t_max)) {
      Wake(o);
      return;
    }
  }
}

}  // namespace rw::physics

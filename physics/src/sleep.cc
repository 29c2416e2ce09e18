// Sleeping: an object at rest is frozen (its ODE bodies disabled, so the
// solver, the contacts and the aerodynamic loads of its sub-steps cost
// nothing) until an awake body touches it, or its load changes: one resting
// on static ground alone while that load holds it in static equilibrium
// (WorldParams::sleep_safety_factor), any other while its load stays within
// WorldParams::sleep_load_fraction of its weight of the load it fell asleep
// under.
#include "world_impl.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rw::physics {
namespace {

using Eigen::Vector2d;

// Ground points of one frame may differ in height by this much (m) and
// still be one plane: the soft contact sinks a resting body by a
// millimetre or so; a body on two surfaces (deck and lower ground) is not on
// one plane.
constexpr double kSupportPlaneTolerance = 0.01;

double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Replaces *p by its convex hull, counter-clockwise (Andrew's monotone
// chain); collinear and repeated points are dropped.
void ConvexHull(std::vector<Vector2d>* p) {
  std::vector<Vector2d>& v = *p;
  std::sort(v.begin(), v.end(), [](const Vector2d& a, const Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (v.size() < 3) return;
  std::vector<Vector2d> h(2 * v.size());
  size_t k = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    while (k >= 2 && Cross(h[k - 1] - h[k - 2], v[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = v[i];
  }
  for (size_t i = v.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(h[k - 1] - h[k - 2], v[i] - h[k - 2]) <= 0.0) --k;
    h[k++] = v[i];
  }
  h.resize(k - 1);
  v = std::move(h);
}

// Returns the distance (m) of x inside edge i of the counter-clockwise
// polygon p (negative outside), less margin.
double Inside(const std::vector<Vector2d>& p, size_t i, const Vector2d& x, double margin) {
  const Vector2d& a = p[i];
  const Vector2d e = (p[(i + 1) % p.size()] - a).normalized();
  return Cross(e, x - a) - margin;
}

}  // namespace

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

void WorldImpl::RecordSupport(Object& o) const {
  o.on_ground = false;
  o.support.clear();
  if (params_.sleep_safety_factor <= 0.0 || o.bodies.size() != 1 ||
      o.spec.shape == ShapeKind::kCable || o.touched_other || o.ground_points.size() < 3) {
    return;
  }
  if (!((o.spec.mass_kg - rho_ * o.volume) > 0.0)) return;  // Floats: no weight to rest on.
  double z_min = o.ground_points[0].z(), z_max = z_min, z_sum = 0.0;
  for (const Vector3d& q : o.ground_points) {
    z_min = std::min(z_min, q.z());
    z_max = std::max(z_max, q.z());
    z_sum += q.z();
    o.support.push_back(q.head<2>());
  }
  if (!(z_max - z_min <= kSupportPlaneTolerance)) {
    o.support.clear();
    return;
  }
  ConvexHull(&o.support);
  const Vector2d c = ToVec(dBodyGetPosition(o.bodies[0])).head<2>();
  // The centre of mass above the shrunk polygon (which has an inside).
  bool above = o.support.size() >= 3;
  for (size_t i = 0; above && i < o.support.size(); ++i) {
    above = Inside(o.support, i, c, params_.sleep_support_margin_m) > 0.0;
  }
  if (!above) {
    o.support.clear();
    return;
  }
  o.support_z = z_sum / static_cast<double>(o.ground_points.size());
  o.on_ground = true;
}

bool WorldImpl::HeldOnGround(const Object& o, const Wrench& w) const {
  const double g = params_.gravity_m_s2;
  const double s = params_.sleep_safety_factor;
  const double weight = (o.spec.mass_kg - rho_ * o.volume) * g;  // Less buoyancy.
  // The load on the body besides the contacts: the air's (BodyLoads:
  // panels and the pressure-gradient force), buoyancy and gravity.
  const Vector3d f = w.head<3>() + Vector3d(0.0, 0.0, -weight);
  const Vector3d com = ToVec(dBodyGetPosition(o.bodies[0]));
  const double normal = -f.z();  // N = W - L_up.
  if (!(normal > 0.0)) return false;
  // Its moment about the point o below the centre of mass, on the contact
  // plane (gravity has none); the normal forces balance its horizontal
  // part with their centre c: N (c - o) = (M_y, -M_x).
  const Vector3d m = w.tail<3>() + Vector3d(0.0, 0.0, com.z() - o.support_z).cross(f);
  const Vector2d at = com.head<2>();
  const Vector2d shift(m.y(), -m.x());  // N (c - o).
  // Tipping: about every edge of the shrunk polygon the overturning moment
  // (W - N) d_o - u . shift, u the inward normal and d_o the distance of o
  // inside the edge, is at most s times the weight's W d_o.
  for (size_t i = 0; i < o.support.size(); ++i) {
    const double d_o = Inside(o.support, i, at, params_.sleep_support_margin_m);
    const Vector2d e = (o.support[(i + 1) % o.support.size()] - o.support[i]).normalized();
    const Vector2d u(-e.y(), e.x());
    const double overturning = (weight - normal) * d_o - u.dot(shift);
    if (!(overturning <= s * weight * d_o)) return false;
  }
  // Sliding and turning: friction of total mu N at the contacts holds any
  // horizontal force up to mu N (all points slipping one way, no moment
  // about c) and, whatever the normal forces' distribution, a pure yaw
  // moment of mu N r, r half the distance from c to the nearest support
  // point (the mean of a rotation about c and the opposite translation);
  // so by convexity it holds |F_h| / (mu N) + |M_z| / (mu N r) <= 1.
  const Vector2d c = at + shift / normal;
  const Vector2d fh = f.head<2>();
  const double yaw = m.z() - Cross(c - at, fh);  // About c.
  double nearest = std::numeric_limits<double>::infinity();
  for (const Vector2d& q : o.support) nearest = std::min(nearest, (q - c).norm());
  const double grip = s * o.spec.friction * normal;
  const double lever = 0.5 * nearest;
  return fh.norm() / grip + std::abs(yaw) / (grip * lever) <= 1.0;
}

void WorldImpl::Sleep(Object& o) {
  // The load it falls asleep under is that of the frozen pose (zero
  // velocity); one resting on the ground that this load does not hold with
  // the margin (at rest, but near sliding or tipping) stays awake as it was.
  std::vector<BodyState>& was = sleep_scratch_;
  was.resize(o.bodies.size());
  for (size_t i = 0; i < o.bodies.size(); ++i) {
    was[i].v = ToVec(dBodyGetLinearVel(o.bodies[i]));
    was[i].w = ToVec(dBodyGetAngularVel(o.bodies[i]));
    dBodySetLinearVel(o.bodies[i], 0, 0, 0);
    dBodySetAngularVel(o.bodies[i], 0, 0, 0);
  }
  BodyLoads(o, &o.sleep_load);
  RecordSupport(o);
  if (o.on_ground && !HeldOnGround(o, o.sleep_load[0])) {
    o.on_ground = false;
    o.support.clear();
    for (size_t i = 0; i < o.bodies.size(); ++i) {
      dBodySetLinearVel(o.bodies[i], was[i].v.x(), was[i].v.y(), was[i].v.z());
      dBodySetAngularVel(o.bodies[i], was[i].w.x(), was[i].w.y(), was[i].w.z());
    }
    return;
  }
  for (dBodyID b : o.bodies) {
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
    dBodyDisable(b);
  }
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
  if (o.on_ground) {
    if (!HeldOnGround(o, now[0])) Wake(o);
    return;
  }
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

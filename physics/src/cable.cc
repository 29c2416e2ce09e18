// Cables: a chain of rigid links on universal joints, hung from an aircraft hook or free.
#include "world_impl.h"

#include <cmath>

namespace rw::physics {

void WorldImpl::BuildCable(Object& o, const Vector3d& top) {
  const ObjectSpec& s = o.spec;
  const int n = s.cable_segments;
  const double diameter = s.dimensions.x();
  const double l = s.dimensions.z() / n;
  o.link_length = l;
  const Quaterniond q = s.initial_orientation.normalized();
  const Vector3d down = q * Vector3d(0, 0, -1);
  // Each link's body z axis points down the cable (away from the hook).
  const Quaterniond q_link = q * Quaterniond(0, 1, 0, 0);
  const double scale = s.aero.reference_area_m2 > 0.0
                           ? s.aero.reference_area_m2 / GeometricReferenceArea(s)
                           : 1.0;
  // The initial shape: straight along `down` from the top; a cable that
  // would reach below the landing surface under its top (a hook lower than
  // the cable is long) goes straight down to the surface and lies along it
  // (its links' axes one radius above it) in the horizontal direction of
  // `down` (of the orientation's x axis if `down` is vertical), so that no
  // link starts inside the ground. Nodes are exactly one link length apart.
  const double z_lie = SurfaceHeightBelow(top) + 0.5 * diameter;
  const bool may_lie = down.z() < 0.0 && top.z() > z_lie;
  Vector3d along(down.x(), down.y(), 0.0);
  if (along.norm() < 1e-6) {
    const Vector3d x = q * Vector3d::UnitX();
    along = Vector3d(x.x(), x.y(), 0.0);
  }
  if (along.norm() < 1e-6) along = Vector3d::UnitX();
  along.normalize();
  bool lying = false;
  // Returns the node one link length on from node p.
  auto next_node = [&](const Vector3d& p) -> Vector3d {
    if (lying) return p + l * along;
    const Vector3d next = p + l * down;
    if (!may_lie || next.z() >= z_lie) return next;
    // This link reaches the surface: its end goes on the lying line at one
    // link length from p (the line meets the straight part at `corner`).
    const double d0 = (p.z() - z_lie) / -down.z();  // p to corner (< l).
    const Vector3d corner = p + d0 * down;
    const double b = d0 * along.dot(down);
    lying = true;
    return corner + (-b + std::sqrt(b * b + l * l - d0 * d0)) * along;
  };
  Vector3d node = top;
  const Vector3d z_axis = q_link * Vector3d::UnitZ();  // = down.
  Vector3d prev_axis = z_axis;
  for (int i = 0; i < n; ++i) {
    dBodyID b = dBodyCreate(world_);
    dMass m;
    // A uniform rod of the link length (the chain theory's rigid link).
    dMassSetCylinderTotal(&m, s.mass_kg / n, 3, 0.5 * diameter, l);
    dBodySetMass(b, &m);
    const Vector3d node_end = next_node(node);
    const Vector3d c = 0.5 * (node + node_end);
    const Vector3d axis = (node_end - node) / l;
    // The link's orientation: the straight one turned by the smallest
    // rotation that takes `down` to the link's axis (at most 90 deg).
    const Vector3d turn = z_axis.cross(axis);
    const double sin_turn = turn.norm();
    Quaterniond q_i = q_link;
    if (sin_turn > 1e-12) {
      const double angle = std::atan2(sin_turn, z_axis.dot(axis));
      q_i = Quaterniond(Eigen::AngleAxisd(angle, turn / sin_turn)) * q_link;
    }
    dBodySetPosition(b, c.x(), c.y(), c.z());
    SetBodyQuat(b, q_i);
    dGeomID g = dCreateCapsule(space_, 0.5 * diameter, l - diameter);
    dGeomSetBody(g, b);
    o.bodies.push_back(b);
    o.geoms.push_back(g);
    // Two control points per link, each for half of its length.
    for (int k = 0; k < 2; ++k) {
      AeroElement e;
      e.kind = ElementKind::kCableSegment;
      e.body = i;
      e.point = Vector3d(0, 0, (k == 0 ? -kGauss : kGauss) * l);
      e.axis = Vector3d(0, 0, 1);
      e.area = diameter * 0.5 * l * scale;
      o.elements.push_back(e);
    }
    if (i > 0) {
      // Universal joint: two axes perpendicular to each other and to the
      // links; at a bend the first is the bend axis.
      dJointID j = dJointCreateUniversal(world_, nullptr);
      dJointAttach(j, o.bodies[i - 1], b);
      dJointSetUniversalAnchor(j, node.x(), node.y(), node.z());
      Vector3d ax1 = prev_axis.cross(axis);
      if (ax1.norm() < 1e-9) ax1 = q_i * Vector3d::UnitX();
      ax1.normalize();
      const Vector3d ax2 = axis.cross(ax1).normalized();
      // ODE re-derives the joint's reference rotation from both axes at each
      // set: setting an axis parallel to the other's current (default) value
      // makes a zero vector ("dRFrom2Axes" message), so set the one that is
      // not parallel to the other's current value first.
      dVector3 cur2;
      dJointGetUniversalAxis2(j, cur2);
      if (std::abs(ax1.dot(Vector3d(cur2[0], cur2[1], cur2[2]))) > 0.5) {
        dJointSetUniversalAxis2(j, ax2.x(), ax2.y(), ax2.z());
        dJointSetUniversalAxis1(j, ax1.x(), ax1.y(), ax1.z());
      } else {
        dJointSetUniversalAxis1(j, ax1.x(), ax1.y(), ax1.z());
        dJointSetUniversalAxis2(j, ax2.x(), ax2.y(), ax2.z());
      }
      o.joints.push_back(j);
    }
    prev_axis = axis;
    node = node_end;
  }
  if (!s.attached_to.empty()) {
    o.hook = dBodyCreate(world_);
    dBodySetKinematic(o.hook);
    dBodySetPosition(o.hook, top.x(), top.y(), top.z());
    auto it = hooks_.find(s.attached_to);
    if (it != hooks_.end()) {
      const Vector3d& v = it->second.velocity;
      dBodySetLinearVel(o.hook, v.x(), v.y(), v.z());
    }
    dJointID j = dJointCreateBall(world_, nullptr);
    dJointAttach(j, o.hook, o.bodies[0]);
    dJointSetBallAnchor(j, top.x(), top.y(), top.z());
    o.joints.push_back(j);
  }
}

void WorldImpl::SetHook(std::string_view id, const Vector3d& p, const Vector3d& v) {
  auto it = hooks_.find(id);
  if (it == hooks_.end()) it = hooks_.emplace(std::string(id), Hook{}).first;
  it->second.position = p;
  it->second.velocity = v;
  for (Object& o : objects_) {
    if (o.live && o.hook != nullptr && o.spec.attached_to == id) {
      if (!o.hook_placed) {
        // First sight of the hook: the cable, built at initial_position, is
        // carried there whole (shape kept, moving with the hook).
        const Vector3d shift = p - ToVec(dBodyGetPosition(o.hook));
        for (dBodyID b : o.bodies) {
          const Vector3d x = ToVec(dBodyGetPosition(b)) + shift;
          dBodySetPosition(b, x.x(), x.y(), x.z());
          dBodySetLinearVel(b, v.x(), v.y(), v.z());
          dBodySetAngularVel(b, 0, 0, 0);
        }
        o.hook_placed = true;
        o.probe_valid = false;
      }
      dBodySetPosition(o.hook, p.x(), p.y(), p.z());
      dBodySetLinearVel(o.hook, v.x(), v.y(), v.z());
    }
  }
}

void WorldImpl::CableNodes(const Object& o, Eigen::Matrix3Xd* nodes) const {
  const int n = static_cast<int>(o.bodies.size());
  if (nodes->cols() != n + 1) nodes->resize(3, n + 1);
  dVector3 p;
  dBodyGetRelPointPos(o.bodies[0], 0, 0, -0.5 * o.link_length, p);
  nodes->col(0) = ToVec(p);
  for (int i = 0; i < n; ++i) {
    dBodyGetRelPointPos(o.bodies[i], 0, 0, 0.5 * o.link_length, p);
    nodes->col(i + 1) = ToVec(p);
  }
}

}  // namespace rw::physics

// Contacts: the ODE near callback that turns colliding geom pairs into contact joints.
#include "world_impl.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace rw::physics {
namespace {

constexpr double kVerticalNormal = 0.999;  // cos(2.6 deg).

}  // namespace

void WorldImpl::NearCallback(void* data, dGeomID g1, dGeomID g2) {
  WorldImpl* w = static_cast<WorldImpl*>(data);
  const uintptr_t t1 = reinterpret_cast<uintptr_t>(dGeomGetData(g1));
  const uintptr_t t2 = reinterpret_cast<uintptr_t>(dGeomGetData(g2));
  if (t1 == t2) return;  // Ground with ground, or links of one cable.
  if (t1 == 0 && t2 == 0) return;
  // Sleeping objects and the ground do not interact; an awake object wakes a
  // sleeping one it touches.
  Object* o1 = t1 != 0 ? &w->objects_[t1 - 1] : nullptr;
  Object* o2 = t2 != 0 ? &w->objects_[t2 - 1] : nullptr;
  const bool awake1 = o1 != nullptr && !o1->asleep;
  const bool awake2 = o2 != nullptr && !o2->asleep;
  if (!awake1 && !awake2) return;
  if (o1 != nullptr && o1->asleep) w->Wake(*o1);
  if (o2 != nullptr && o2->asleep) w->Wake(*o2);
  dBodyID b1 = dGeomGetBody(g1);
  dBodyID b2 = dGeomGetBody(g2);
  // Ground has no material of its own: an object-ground contact takes the
  // object's friction and restitution; a pair takes their geometric-mean
  // friction and mean restitution.
  double mu, e;
  if (t1 != 0 && t2 != 0) {
    const ObjectSpec& s1 = w->objects_[t1 - 1].spec;
    const ObjectSpec& s2 = w->objects_[t2 - 1].spec;
    mu = std::sqrt(s1.friction * s2.friction);
    e = 0.5 * (s1.restitution + s2.restitution);
  } else {
    const ObjectSpec& so = w->objects_[(t1 != 0 ? t1 : t2) - 1].spec;
    mu = so.friction;
    e = so.restitution;
  }
  const bool cable_link = (o1 != nullptr && o1->spec.shape == ShapeKind::kCable) ||
                          (o2 != nullptr && o2->spec.shape == ShapeKind::kCable);
  const int max = std::min({w->params_.max_contacts_per_pair, kMaxContacts,
                            cable_link ? w->params_.cable_link_contacts : kMaxContacts});
  const int n = dCollide(g1, g2, max, &w->contact_buf_[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    dContact& c = w->contact_buf_[i];
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    if (e > 0.0) c.surface.mode |= dContactBounce;
    c.surface.mu = mu;
    c.surface.bounce = e;
    c.surface.bounce_vel = w->params_.bounce_velocity_m_s;
    c.surface.soft_erp = w->params_.contact_erp;
    c.surface.soft_cfm = w->params_.contact_cfm;
    dJointID j = dJointCreateContact(w->world_, w->contacts_, &c);
    dJointAttach(j, b1, b2);
  }
  if (n > 0) w->LogContacts(t1, t2, n, mu > 0.0 ? 3 : 1);  // Normal (+ two friction) rows each.
  // The support of a body resting on static geometry (sleep.cc): its points
  // of contact through a horizontal surface (the normal within 2.6 deg of
  // vertical); any other contact makes it touched.
  if (o1 != nullptr && o2 != nullptr) {
    if (n > 0) o1->touched_other = o2->touched_other = true;
  } else if (o1 != nullptr || o2 != nullptr) {
    Object* o = o1 != nullptr ? o1 : o2;
    for (int i = 0; i < n; ++i) {
      const dContactGeom& c = w->contact_buf_[i].geom;
      if (std::abs(c.normal[2]) >= kVerticalNormal) {
        o->ground_points.emplace_back(c.pos[0], c.pos[1], c.pos[2]);
      } else {
        o->touched_other = true;
      }
    }
  }
}

}  // namespace rw::physics

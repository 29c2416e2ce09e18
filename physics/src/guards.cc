// Guards: an object whose state goes non-finite or too fast is reset to its state at the start of
// the frame, and removed after too many frames in a row.
#include "world_impl.h"

#include <string>

namespace rw::physics {

void WorldImpl::SaveGood(Object& o) {
  for (size_t i = 0; i < o.bodies.size(); ++i) {
    dBodyID b = o.bodies[i];
    BodyState& s = o.last_good[i];
    s.p = ToVec(dBodyGetPosition(b));
    s.q = BodyQuat(b);
    s.v = ToVec(dBodyGetLinearVel(b));
    s.w = ToVec(dBodyGetAngularVel(b));
  }
}

void WorldImpl::RestoreGood(Object& o) {
  for (size_t i = 0; i < o.bodies.size(); ++i) {
    dBodyID b = o.bodies[i];
    const BodyState& s = o.last_good[i];
    dBodySetPosition(b, s.p.x(), s.p.y(), s.p.z());
    SetBodyQuat(b, s.q);
    dBodySetLinearVel(b, s.v.x(), s.v.y(), s.v.z());
    dBodySetAngularVel(b, s.w.x(), s.w.y(), s.w.z());
    dBodySetForce(b, 0, 0, 0);
    dBodySetTorque(b, 0, 0, 0);
  }
}

void WorldImpl::Guard(Object& o) {
  for (dBodyID b : o.bodies) {
    const Vector3d p = ToVec(dBodyGetPosition(b));
    const Vector3d v = ToVec(dBodyGetLinearVel(b));
    const Vector3d w = ToVec(dBodyGetAngularVel(b));
    const Eigen::Vector4d q = BodyQuat(b).coeffs();
    std::string why;
    if (!p.allFinite() || !v.allFinite() || !w.allFinite() || !q.allFinite()) {
      why = "non-finite state";
    } else if (v.norm() > params_.max_speed_m_s) {
      why = "speed " + Num(v.norm()) + " m/s above the bound " + Num(params_.max_speed_m_s) + " m/s";
    } else if (w.norm() > params_.max_angular_speed_rad_s) {
      why = "angular speed " + Num(w.norm()) + " rad/s above the bound " +
            Num(params_.max_angular_speed_rad_s) + " rad/s";
    }
    if (why.empty()) continue;
    RestoreGood(o);
    o.probe_valid = false;  // The reset jumps the body: no path derivative across it.
    if (!o.reset_this_frame) {
      o.reset_this_frame = true;
      ++o.consecutive_resets;
      if (o.consecutive_resets > params_.max_consecutive_resets) {
        o.remove_pending = true;
        Event(o, why + ": removed after " + std::to_string(params_.max_consecutive_resets) +
                     " consecutive resets");
        for (dBodyID bb : o.bodies) dBodyDisable(bb);
        for (dGeomID g : o.geoms) dGeomDisable(g);
      } else {
        Event(o, why + ": reset to its state at the start of the frame");
      }
    }
    return;
  }
}

}  // namespace rw::physics

// Snapshots: saving and restoring the state of every object.
#include "world_impl.h"

namespace rw::physics {
namespace {

// Number of doubles saved per body: position 3, quaternion 4, velocity 3, angular 3.
constexpr int kBodyStateSize = 13;

}  // namespace

void WorldImpl::Save(WorldSnapshot* s) const {
  s->time_s = time_s_;
  s->frames = frames_;
  s->quick_step_seed = quick_step_seed_;
  s->generations.clear();
  s->data.clear();
  for (const Object& o : objects_) {
    s->generations.push_back(o.live ? o.generation : 0);
    if (!o.live) continue;
    for (dBodyID b : o.bodies) {
      const dReal* p = dBodyGetPosition(b);
      const dReal* q = dBodyGetQuaternion(b);
      const dReal* v = dBodyGetLinearVel(b);
      const dReal* w = dBodyGetAngularVel(b);
      s->data.insert(s->data.end(), {p[0], p[1], p[2], q[0], q[1], q[2], q[3], v[0], v[1],
                                     v[2], w[0], w[1], w[2]});
    }
    if (o.hook != nullptr) {
      const dReal* p = dBodyGetPosition(o.hook);
      const dReal* v = dBodyGetLinearVel(o.hook);
      s->data.insert(s->data.end(), {p[0], p[1], p[2], v[0], v[1], v[2]});
    }
    s->data.insert(s->data.end(), {o.rest_timer, o.at_rest ? 1.0 : 0.0,
                                   static_cast<double>(o.consecutive_resets),
                                   o.probe_valid ? 1.0 : 0.0, o.probe_t, o.probe_u.x(),
                                   o.probe_u.y(), o.probe_u.z(), o.probe_x.x(),
                                   o.probe_x.y(), o.probe_x.z()});
    s->data.push_back(static_cast<double>(o.rest_anchor.size()));
    for (const Vector3d& a : o.rest_anchor) s->data.insert(s->data.end(), {a.x(), a.y(), a.z()});
    s->data.push_back(o.hook_placed ? 1.0 : 0.0);
    s->data.push_back(o.awake_timer);
    s->data.push_back(o.asleep ? 1.0 : 0.0);
    if (o.asleep) {
      for (const Wrench& w : o.sleep_load) s->data.insert(s->data.end(), w.data(), w.data() + 6);
      s->data.insert(s->data.end(), {o.on_ground ? 1.0 : 0.0, o.support_z,
                                     static_cast<double>(o.support.size())});
      for (const Eigen::Vector2d& q : o.support) s->data.insert(s->data.end(), {q.x(), q.y()});
    }
  }
}

core::Status WorldImpl::Restore(const WorldSnapshot& s) {
  bool same = s.generations.size() == objects_.size();
  for (size_t i = 0; same && i < objects_.size(); ++i) {
    same = s.generations[i] == (objects_[i].live ? objects_[i].generation : 0);
  }
  if (!same) return core::Status::Error("snapshot was saved with a different object set");
  EnsureOdeForThisThread();
  size_t k = 0;
  const std::vector<double>& d = s.data;
  for (Object& o : objects_) {
    if (!o.live) continue;
    for (dBodyID b : o.bodies) {
      dBodySetPosition(b, d[k], d[k + 1], d[k + 2]);
      dQuaternion q = {d[k + 3], d[k + 4], d[k + 5], d[k + 6]};
      dBodySetQuaternion(b, q);
      dBodySetLinearVel(b, d[k + 7], d[k + 8], d[k + 9]);
      dBodySetAngularVel(b, d[k + 10], d[k + 11], d[k + 12]);
      dBodySetForce(b, 0, 0, 0);
      dBodySetTorque(b, 0, 0, 0);
      k += kBodyStateSize;
    }
    if (o.hook != nullptr) {
      dBodySetPosition(o.hook, d[k], d[k + 1], d[k + 2]);
      dBodySetLinearVel(o.hook, d[k + 3], d[k + 4], d[k + 5]);
      k += 6;
    }
    o.rest_timer = d[k];
    o.at_rest = d[k + 1] != 0.0;
    o.consecutive_resets = static_cast<int>(d[k + 2]);
    o.probe_valid = d[k + 3] != 0.0;
    o.probe_t = d[k + 4];
    o.probe_u = Vector3d(d[k + 5], d[k + 6], d[k + 7]);
    o.probe_x = Vector3d(d[k + 8], d[k + 9], d[k + 10]);
    k += 11;
    o.rest_anchor.resize(static_cast<size_t>(d[k++]));
    for (Vector3d& a : o.rest_anchor) {
      a = Vector3d(d[k], d[k + 1], d[k + 2]);
      k += 3;
    }
    o.hook_placed = d[k++] != 0.0;
    o.awake_timer = d[k++];
    o.asleep = d[k++] != 0.0;
    o.sleep_load.clear();
    if (o.asleep) {
      for (size_t b = 0; b < o.bodies.size(); ++b, k += 6) {
        o.sleep_load.push_back(Wrench(Eigen::Map<const Wrench>(&d[k])));
      }
      o.on_ground = d[k] != 0.0;
      o.support_z = d[k + 1];
      o.support.resize(static_cast<size_t>(d[k + 2]));
      k += 3;
      for (Eigen::Vector2d& q : o.support) {
        q = Eigen::Vector2d(d[k], d[k + 1]);
        k += 2;
      }
    } else {
      o.on_ground = false;
      o.support.clear();
    }
    for (dBodyID b : o.bodies) {
      if (o.asleep) {
        dBodyDisable(b);
      } else {
        dBodyEnable(b);
      }
    }
  }
  time_s_ = s.time_s;
  frames_ = s.frames;
  quick_step_seed_ = s.quick_step_seed;
  return core::Status::Ok();
}

}  // namespace rw::physics

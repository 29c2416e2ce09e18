// Object slots: adding objects into generational slots and removing them.
#include "world_impl.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace rw::physics {

core::Result<ObjectHandle> WorldImpl::Add(const ObjectSpec& spec) {
  EnsureOdeForThisThread();
  if (core::Status s = ValidateObjectSpec(spec); !s.ok()) return s;
  if (Find(spec.object_id).valid()) {
    return core::Status::Error("object '" + spec.object_id + "': object_id already in use");
  }
  Vector3d top = spec.initial_position;  // A cable's top node: its hook, if attached.
  bool top_known = spec.attached_to.empty();
  if (spec.shape == ShapeKind::kCable) {
    if (!spec.attached_to.empty()) {
      auto it = hooks_.find(spec.attached_to);
      if (it != hooks_.end()) {
        top = it->second.position;
        top_known = true;
      }
    }
    // A top below the surface (by more than round-off), or a cable hanging
    // down from a top at the surface, would be built inside the ground (a
    // free cable may lie on it, its axis one radius up). A cable on a hook
    // not set yet (its aircraft not seen yet) is built at initial_position
    // and moved with the hook once SetHook names it: not checked here.
    const double z_lie = SurfaceHeightBelow(top) + 0.5 * spec.dimensions.x();
    const double eps = 1e-9 * std::max(1.0, std::abs(z_lie));
    const bool hangs = (spec.initial_orientation.normalized() * Vector3d(0, 0, -1)).z() < -1e-9;
    if (top_known && (!(top.z() >= z_lie - eps) || (hangs && !(top.z() > z_lie + eps)))) {
      return core::Status::Error("object '" + spec.object_id + "': its top (" +
                                 (spec.attached_to.empty() ? std::string("initial_position") :
                                                             "hook '" + spec.attached_to + "'") +
                                 ", z = " + Num(top.z()) + " m) is not above the landing surface");
    }
  }
  uint32_t index = 0;
  while (index < objects_.size() && objects_[index].live) ++index;
  if (index == objects_.size()) objects_.emplace_back();
  Object& o = objects_[index];
  const uint32_t generation = o.generation;
  o = Object{};
  o.generation = generation;
  o.live = true;
  o.spec = spec;
  o.spec.initial_orientation.normalize();
  o.aero_model.k1 = spec.aero.k1;
  o.aero_model.k2 = spec.aero.k2;
  o.aero_model.cd0 = spec.aero.cd0;
  o.aero_model.cp_separated = spec.aero.cp_separated;
  o.ref_length = ReferenceLength(spec);
  const uintptr_t tag = index + 1;
  if (spec.shape == ShapeKind::kCable) {
    BuildCable(o, top);
    o.hook_placed = top_known;
  } else {
    BuildRigid(o);
  }
  for (dGeomID g : o.geoms) dGeomSetData(g, reinterpret_cast<void*>(tag));
  o.last_good.resize(o.bodies.size());
  SaveGood(o);
  Relayout();
  return ObjectHandle{index, o.generation};
}

void WorldImpl::Destroy(Object& o) {
  // What rested on it may lose its support: sleepers whose bounding boxes
  // come within 1 cm of its geoms' are woken (the others do not touch it).
  std::vector<std::array<dReal, 6>> boxes;
  for (dGeomID g : o.geoms) {
    std::array<dReal, 6> b;
    dGeomGetAABB(g, b.data());
    boxes.push_back(b);
  }
  o.asleep = false;
  for (Object& other : objects_) {
    if (other.live && other.asleep && &other != &o && TouchesBoxes(other, boxes, 0.01)) Wake(other);
  }
  for (dJointID j : o.joints) dJointDestroy(j);
  for (dGeomID g : o.geoms) dGeomDestroy(g);
  for (dBodyID b : o.bodies) dBodyDestroy(b);
  if (o.hook != nullptr) dBodyDestroy(o.hook);
  o.joints.clear();
  o.geoms.clear();
  o.bodies.clear();
  o.hook = nullptr;
  o.live = false;
  o.generation = o.generation + 1 == 0 ? 1 : o.generation + 1;
}

bool WorldImpl::Remove(ObjectHandle h) {
  Object* o = Get(h);
  if (o == nullptr) return false;
  EnsureOdeForThisThread();
  Destroy(*o);
  Relayout();
  return true;
}

}  // namespace rw::physics

#include "rw/physics/world.h"

#include <ode/ode.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>

#include "rw/core/aero_coefficients.h"

namespace rw::physics {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kMaxContacts = 32;
// Number of doubles saved per body: position 3, quaternion 4, velocity 3, angular 3.
constexpr int kBodyStateSize = 13;

bool g_mt_collisions = false;

// Held around collision detection when this ODE build's collision data is
// process-global (no ODE_EXT_mt_collisions, as in Debian's libode), so that
// worlds stepped on different threads never collide concurrently.
std::mutex& CollisionMutex() {
  static std::mutex m;
  return m;
}

// dInitODE2 must run once per process; every thread that uses ODE's
// collision code needs its own per-thread data.
void EnsureOdeForThisThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    g_mt_collisions = dCheckConfiguration("ODE_EXT_mt_collisions") != 0;
  });
  thread_local bool allocated = false;
  if (!allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    allocated = true;
  }
}

Vector3d ToVec(const dReal* p) { return Vector3d(p[0], p[1], p[2]); }

Matrix3d ToMat(const dReal* r) {
  // ODE stores rotations as 3x4 row-major matrices.
  Matrix3d m;
  m << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  return m;
}

Quaterniond BodyQuat(dBodyID b) {
  const dReal* q = dBodyGetQuaternion(b);
  return Quaterniond(q[0], q[1], q[2], q[3]);
}

void SetBodyQuat(dBodyID b, const Quaterniond& q) {
  dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(b, dq);
}

// One aerodynamic element: a control point fixed in a body, with what is
// needed to turn the local relative wind into a force.
enum class ElementKind { kPanel, kCableSegment, kTable };
struct AeroElement {
  ElementKind kind = ElementKind::kPanel;
  int body = 0;            // Index into Object::bodies.
  Vector3d point{0, 0, 0};  // Control point in body axes (m), from the centre of mass.
  Vector3d axis{0, 0, 1};   // Panel: outward unit normal; cable: link axis (body axes).
  double area = 0.0;        // Reference area of the element (m^2), after scaling.
  bool sharp_edged = false;  // Panel of a flat sharp-edged face: separated-flow suction applies.
};

struct BodyState {
  Vector3d p, v, w;
  Quaterniond q;
};

struct Object {
  ObjectSpec spec;
  uint32_t generation = 1;
  bool live = false;
  std::vector<dBodyID> bodies;
  std::vector<dGeomID> geoms;
  std::vector<dJointID> joints;
  dBodyID hook = nullptr;          // Kinematic hook body (attached cable).
  std::vector<AeroElement> elements;
  std::vector<BodyState> last_good;  // State at the start of the frame.
  core::NewtonianBlendModel model;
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
  bool aero_ok = true;               // Air samples finite this frame.
  bool reset_this_frame = false;
  bool remove_pending = false;
  int consecutive_resets = 0;
};

struct Hook {
  Vector3d position{0, 0, 0};
  Vector3d velocity{0, 0, 0};
};

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

class WorldImpl {
 public:
  explicit WorldImpl(const WorldParams& p) : params_(p), rho_(p.air_density_kg_m3) {
    EnsureOdeForThisThread();
    world_ = dWorldCreate();
    // ODE's default step threading implementation is one process-wide
    // object; a world of its own keeps worlds on different threads apart.
    threading_ = dThreadingAllocateSelfThreadedImplementation();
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
    dWorldSetAutoDisableFlag(world_, 0);  // at_rest is reported, never frozen.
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

  ~WorldImpl() {
    EnsureOdeForThisThread();
    dJointGroupDestroy(contacts_);
    dSpaceDestroy(space_);  // Destroys the geoms it holds.
    dWorldDestroy(world_);  // Destroys bodies and joints.
    dThreadingFreeImplementation(threading_);
  }

  ObjectHandle Add(const ObjectSpec& spec, std::string* error);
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
  void Step(core::FlowField& flow, double dt);
  void SetHook(std::string_view id, const Vector3d& p, const Vector3d& v);
  void Save(WorldSnapshot* s) const;
  bool Restore(const WorldSnapshot& s, std::string* error);
  void SetAirDensity(double rho);
  bool Pose(const Object& o, ObjectPose* pose) const;
  void CableNodes(const Object& o, Eigen::Matrix3Xd* nodes) const;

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

 private:
  void BuildRigid(Object& o);
  void BuildCable(Object& o, const Vector3d& top);
  void Relayout();
  void SamplePoints();
  void SampleFlow(core::FlowField& flow, double t);
  void UpdateFluidForce(Object& o, double t);
  void ApplyAero(Object& o);
  void ApplyBuoyancy(Object& o);
  // Returns a rigid body's translational inertia (kg): its mass plus the
  // added mass C_a rho V (WorldParams::added_mass_coefficient), which has
  // no weight (ApplyBuoyancy cancels gravity's pull on it); the inertia
  // tensor stays the body's own. REQUIRES: o.volume set.
  double InertialMass(const Object& o) const {
    return o.spec.mass_kg + params_.added_mass_coefficient * rho_ * o.volume;
  }
  double SurfaceHeightBelow(const Vector3d& p) const;
  double GroundExposure(const Vector3d& n, const Vector3d& p) const;
  void Guard(Object& o);
  void SaveGood(Object& o);
  void RestoreGood(Object& o);
  void Destroy(Object& o);
  void Event(const Object& o, std::string message) {
    events_.push_back(PhysicsEvent{o.spec.object_id, std::move(message)});
  }
  static void NearCallback(void* data, dGeomID g1, dGeomID g2);

  dWorldID world_ = nullptr;
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID space_ = nullptr;
  dJointGroupID contacts_ = nullptr;
  dContact contact_buf_[kMaxContacts];
};

namespace {

void AddPanel(std::vector<AeroElement>* out, const Vector3d& p, const Vector3d& n, double area,
              bool sharp_edged = false) {
  AeroElement e;
  e.kind = ElementKind::kPanel;
  e.point = p;
  e.axis = n.normalized();
  e.area = area;
  e.sharp_edged = sharp_edged;
  out->push_back(e);
}

// Two-point Gauss-Legendre abscissa on [-1/2, 1/2]: the control points of a
// face split in two sit here, which integrates the pressure moment of a
// linearly sheared flow (a cubic integrand) exactly.
constexpr double kGauss = 0.28867513459481287;  // 1 / (2 sqrt(3))

// Box faces, each with 2 x 2 Gauss control points of a quarter of the face
// area each (so that a flow gradient across a face gives the right moment).
void BoxPanels(const Vector3d& d, std::vector<AeroElement>* out) {
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int sign = -1; sign <= 1; sign += 2) {
      for (int iu = 0; iu < 2; ++iu) {
        for (int iv = 0; iv < 2; ++iv) {
          Vector3d p = Vector3d::Zero();
          p[axis] = 0.5 * sign * d[axis];
          p[u] = (iu == 0 ? -kGauss : kGauss) * d[u];
          p[v] = (iv == 0 ? -kGauss : kGauss) * d[v];
          Vector3d n = Vector3d::Zero();
          n[axis] = sign;
          AddPanel(out, p, n, 0.25 * d[u] * d[v], /*sharp_edged=*/true);
        }
      }
    }
  }
}

// A spherical zone of radius r centred at c (body axes): polar angle from
// theta0 to theta1 (from +z), in bands x sectors panels at their mid angles.
void SphereZonePanels(double r, const Vector3d& c, double theta0, double theta1, int bands,
                      int sectors, std::vector<AeroElement>* out) {
  const double dt = (theta1 - theta0) / bands;
  const double dp = 2.0 * kPi / sectors;
  for (int i = 0; i < bands; ++i) {
    const double t0 = theta0 + i * dt, t1 = t0 + dt, tm = 0.5 * (t0 + t1);
    const double area = r * r * (std::cos(t0) - std::cos(t1)) * dp;
    for (int j = 0; j < sectors; ++j) {
      const double ph = (j + 0.5) * dp;
      const Vector3d n(std::sin(tm) * std::cos(ph), std::sin(tm) * std::sin(ph), std::cos(tm));
      AddPanel(out, c + r * n, n, area);
    }
  }
}

// The side of a cylinder of radius r from z0 to z1 (body axes): sectors
// azimuthal strips, each with two axial Gauss control points.
void CylinderSidePanels(double r, double z0, double z1, int sectors,
                        std::vector<AeroElement>* out) {
  const double dp = 2.0 * kPi / sectors;
  const double len = z1 - z0, zm = 0.5 * (z0 + z1);
  for (int i = 0; i < 2; ++i) {
    const double z = zm + (i == 0 ? -kGauss : kGauss) * len;
    for (int j = 0; j < sectors; ++j) {
      const double ph = (j + 0.5) * dp;
      const Vector3d n(std::cos(ph), std::sin(ph), 0.0);
      AddPanel(out, Vector3d(r * n.x(), r * n.y(), z), n, 0.5 * r * dp * len);
    }
  }
}

// A flat disc cap of radius r at height z facing sign*z, in 4 quadrants.
void DiscPanels(double r, double z, int sign, std::vector<AeroElement>* out) {
  const double rc = 4.0 * r / (3.0 * kPi) * std::sqrt(2.0);  // Quadrant centroid distance.
  for (int k = 0; k < 4; ++k) {
    const double ph = kPi / 4 + k * kPi / 2;
    AddPanel(out, Vector3d(rc * std::cos(ph), rc * std::sin(ph), z), Vector3d(0, 0, sign),
             0.25 * kPi * r * r, /*sharp_edged=*/true);
  }
}

// Returns the volume (m^3) of a rigid object's shape (see ObjectSpec::dimensions).
double ShapeVolume(const ObjectSpec& s) {
  const Vector3d& d = s.dimensions;
  switch (s.shape) {
    case ShapeKind::kBox: return d.x() * d.y() * d.z();
    case ShapeKind::kSphere: return 4.0 / 3.0 * kPi * d.x() * d.x() * d.x();
    case ShapeKind::kCylinder: return kPi * d.x() * d.x() * d.z();
    case ShapeKind::kCapsule:
      return kPi * d.x() * d.x() * (d.z() - 2.0 * d.x()) + 4.0 / 3.0 * kPi * d.x() * d.x() * d.x();
    case ShapeKind::kCable: return 0.0;
  }
  return 0.0;
}

// Tabulated-model control points: 2 x 2 x 2 Gauss points of the body's
// bounding box, each carrying an eighth of the reference area.
void TablePoints(const Vector3d& half_extent, double area, std::vector<AeroElement>* out) {
  const double g = 2.0 * kGauss;  // Gauss abscissa on [-1, 1].
  for (int i = 0; i < 8; ++i) {
    AeroElement e;
    e.kind = ElementKind::kTable;
    e.point = Vector3d((i & 1) ? g : -g, (i & 2) ? g : -g, (i & 4) ? g : -g)
                  .cwiseProduct(half_extent);
    e.area = area / 8.0;
    out->push_back(e);
  }
}

}  // namespace

void WorldImpl::BuildRigid(Object& o) {
  const ObjectSpec& s = o.spec;
  const Vector3d& d = s.dimensions;
  dBodyID b = dBodyCreate(world_);
  dMass m;
  dGeomID g = nullptr;
  Vector3d half(0, 0, 0);
  switch (s.shape) {
    case ShapeKind::kBox:
      dMassSetBoxTotal(&m, s.mass_kg, d.x(), d.y(), d.z());
      g = dCreateBox(space_, d.x(), d.y(), d.z());
      half = 0.5 * d;
      break;
    case ShapeKind::kSphere:
      dMassSetSphereTotal(&m, s.mass_kg, d.x());
      g = dCreateSphere(space_, d.x());
      half = Vector3d::Constant(d.x());
      break;
    case ShapeKind::kCylinder:
      dMassSetCylinderTotal(&m, s.mass_kg, 3, d.x(), d.z());
      g = dCreateCylinder(space_, d.x(), d.z());
      half = Vector3d(d.x(), d.x(), 0.5 * d.z());
      break;
    case ShapeKind::kCapsule:
      dMassSetCapsuleTotal(&m, s.mass_kg, 3, d.x(), d.z() - 2.0 * d.x());
      g = dCreateCapsule(space_, d.x(), d.z() - 2.0 * d.x());
      half = Vector3d(d.x(), d.x(), 0.5 * d.z());
      break;
    case ShapeKind::kCable:
      return;  // Not a rigid body.
  }
  o.volume = ShapeVolume(s);
  m.mass = InertialMass(o);
  dBodySetMass(b, &m);
  dGeomSetBody(g, b);
  dBodySetPosition(b, s.initial_position.x(), s.initial_position.y(), s.initial_position.z());
  SetBodyQuat(b, s.initial_orientation.normalized());
  o.bodies.push_back(b);
  o.geoms.push_back(g);
  o.probe_h = std::max(0.01, 0.5 * std::cbrt(o.volume));

  const double a_geom = GeometricReferenceArea(s);
  const double a_ref = s.aero.reference_area_m2 > 0.0 ? s.aero.reference_area_m2 : a_geom;
  if (s.aero.table != nullptr) {
    TablePoints(half, a_ref, &o.elements);
    return;
  }
  switch (s.shape) {
    case ShapeKind::kBox: BoxPanels(d, &o.elements); break;
    case ShapeKind::kSphere:
      SphereZonePanels(d.x(), Vector3d::Zero(), 0.0, kPi, 12, 24, &o.elements);
      break;
    case ShapeKind::kCylinder:
      CylinderSidePanels(d.x(), -0.5 * d.z(), 0.5 * d.z(), 16, &o.elements);
      DiscPanels(d.x(), 0.5 * d.z(), 1, &o.elements);
      DiscPanels(d.x(), -0.5 * d.z(), -1, &o.elements);
      break;
    case ShapeKind::kCapsule: {
      const double hl = 0.5 * d.z() - d.x();
      CylinderSidePanels(d.x(), -hl, hl, 16, &o.elements);
      SphereZonePanels(d.x(), Vector3d(0, 0, hl), 0.0, kPi / 2, 4, 16, &o.elements);
      SphereZonePanels(d.x(), Vector3d(0, 0, -hl), kPi / 2, kPi, 4, 16, &o.elements);
      break;
    }
    case ShapeKind::kCable: break;
  }
  // Scale the geometric panel areas to the spec's reference area.
  if (s.aero.reference_area_m2 > 0.0) {
    const double scale = s.aero.reference_area_m2 / a_geom;
    for (AeroElement& e : o.elements) e.area *= scale;
  }
}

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

ObjectHandle WorldImpl::Add(const ObjectSpec& spec, std::string* error) {
  EnsureOdeForThisThread();
  if (!ValidateObjectSpec(spec, error)) return ObjectHandle{};
  if (Find(spec.object_id).valid()) {
    if (error != nullptr) *error = "object '" + spec.object_id + "': object_id already in use";
    return ObjectHandle{};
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
      if (error != nullptr) {
        *error = "object '" + spec.object_id + "': its top (" +
                 (spec.attached_to.empty() ? std::string("initial_position") :
                                             "hook '" + spec.attached_to + "'") +
                 ", z = " + Num(top.z()) + " m) is not above the landing surface";
      }
      return ObjectHandle{};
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
  o.model.k1 = spec.aero.k1;
  o.model.k2 = spec.aero.k2;
  o.model.cd0 = spec.aero.cd0;
  o.model.cp_separated = spec.aero.cp_separated;
  o.ref_length = ReferenceLength(spec);
  const uintptr_t tag = index + 1;
  if (spec.shape == ShapeKind::kCable) {
    BuildCable(o, top);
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

void WorldImpl::Relayout() {
  int n = 0;
  for (Object& o : objects_) {
    if (!o.live) continue;
    o.point_offset = n;
    n += static_cast<int>(o.elements.size());
  }
  for (Object& o : objects_) {
    o.probe_offset = -1;
    if (!o.live || o.volume <= 0.0 || !params_.pressure_gradient_force) continue;
    o.probe_offset = n;
    n += 7;
  }
  point_count_ = n;
  points_.resize(3, n);
  air_.resize(3, n);
  air_.setZero();
}

void WorldImpl::SetHook(std::string_view id, const Vector3d& p, const Vector3d& v) {
  auto it = hooks_.find(id);
  if (it == hooks_.end()) it = hooks_.emplace(std::string(id), Hook{}).first;
  it->second.position = p;
  it->second.velocity = v;
  for (Object& o : objects_) {
    if (o.live && o.hook != nullptr && o.spec.attached_to == id) {
      dBodySetPosition(o.hook, p.x(), p.y(), p.z());
      dBodySetLinearVel(o.hook, v.x(), v.y(), v.z());
    }
  }
}

void WorldImpl::SamplePoints() {
  for (const Object& o : objects_) {
    if (!o.live) continue;
    for (size_t k = 0; k < o.elements.size(); ++k) {
      const AeroElement& e = o.elements[k];
      dVector3 p;
      dBodyGetRelPointPos(o.bodies[e.body], e.point.x(), e.point.y(), e.point.z(), p);
      points_.col(o.point_offset + static_cast<int>(k)) = ToVec(p);
    }
    if (o.probe_offset >= 0) {
      const Vector3d c = ToVec(dBodyGetPosition(o.bodies[0]));
      points_.col(o.probe_offset) = c;
      for (int a = 0; a < 3; ++a) {
        points_.col(o.probe_offset + 1 + 2 * a) = c + o.probe_h * Vector3d::Unit(a);
        points_.col(o.probe_offset + 2 + 2 * a) = c - o.probe_h * Vector3d::Unit(a);
      }
    }
  }
}

void WorldImpl::SampleFlow(core::FlowField& flow, double t) {
  if (point_count_ == 0) return;
  SamplePoints();
  flow.Velocity(points_, air_);
  for (Object& o : objects_) {
    if (!o.live) continue;
    bool ok = air_.middleCols(o.point_offset, static_cast<int>(o.elements.size())).allFinite();
    if (o.probe_offset >= 0) ok = ok && air_.middleCols(o.probe_offset, 7).allFinite();
    if (!ok && o.aero_ok) Event(o, "non-finite air velocity at its control points: no aerodynamic load this frame");
    o.aero_ok = ok;
    UpdateFluidForce(o, t);
  }
}

void WorldImpl::UpdateFluidForce(Object& o, double t) {
  // The undisturbed flow's pressure gradient, -grad p = rho (Du/Dt - g),
  // integrates over a closed body to rho V (Du/Dt - g): its -g part is the
  // buoyancy (ApplyBuoyancy), its Du/Dt part the Froude-Krylov force of
  // an accelerating flow, which the panel loads (from the relative wind
  // alone) leave out. Du/Dt = du/dt|_path + J (u - w): the change of the
  // air velocity at the moving centre between samples, which holds
  // du/dt + J w with w = (x - x_prev) / dt the centre's mean velocity over
  // that interval, plus the convective part J (u - w), J = du/dx by central
  // differences over +-h (the body-averaged gradient; one-sided upward
  // where the lower probe would be under the landing surface). w, not the
  // body's velocity now (which differs from w by its acceleration times
  // dt / 2), is what cancels: the body's motion never enters the air's
  // acceleration, exactly so in a steady linear flow. Without a previous
  // sample (a new or reset body, after non-finite air) Du/Dt = J u, the
  // steady part. The added mass's share, C_a rho V Du/Dt, is applied with
  // this force in ApplyBuoyancy (its inertia is in the body's ODE mass).
  // With flow_every_substep the samples are dated by sub-step while a flow
  // refreshed once per frame (the wake's) changes only between frames: its
  // change then lands in the frame's first sub-step, h instead of dt, with
  // the same impulse rho V du. See WorldParams::pressure_gradient_force.
  o.fluid_force.setZero();
  if (o.probe_offset < 0) return;
  if (!o.aero_ok) {
    o.probe_valid = false;
    return;
  }
  const int c = o.probe_offset;
  const Vector3d u0 = air_.col(c);
  const Vector3d x0 = points_.col(c);
  Matrix3d jac;
  for (int a = 0; a < 2; ++a) {
    jac.col(a) = (air_.col(c + 1 + 2 * a) - air_.col(c + 2 + 2 * a)) / (2.0 * o.probe_h);
  }
  if (x0.z() - o.probe_h > SurfaceHeightBelow(x0)) {
    jac.col(2) = (air_.col(c + 5) - air_.col(c + 6)) / (2.0 * o.probe_h);
  } else {
    jac.col(2) = (air_.col(c + 5) - u0) / o.probe_h;
  }
  Vector3d accel = jac * u0;
  const double dt = t - o.probe_t;
  if (o.probe_valid && dt > 0.0) accel += (u0 - o.probe_u - jac * (x0 - o.probe_x)) / dt;
  o.probe_u = u0;
  o.probe_x = x0;
  o.probe_t = t;
  o.probe_valid = true;
  o.fluid_force = rho_ * o.volume * accel;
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

double WorldImpl::GroundExposure(const Vector3d& n, const Vector3d& p) const {
  const double down = std::max(0.0, -n.z());
  if (down == 0.0) return 1.0;
  const double gap = std::max(0.0, p.z() - SurfaceHeightBelow(p));
  const double shielded = std::max(0.0, 1.0 - gap / params_.ground_shield_gap_m);
  return 1.0 - down * shielded;
}

void WorldImpl::ApplyBuoyancy(Object& o) {
  // The panel pressures are referred to one static pressure, the flow
  // model's; the hydrostatic part, dp/dz = -rho g, integrates over the
  // closed surface to rho g V upward at the centre of volume (Archimedes),
  // which is the centre of mass of these uniform bodies. Rigid bodies only:
  // a cable's displaced air is < 1e-3 of its mass (steel).
  // The added mass C_a rho V (see WorldParams::added_mass_coefficient) is
  // part of the body's ODE mass, so gravity pulls it too: that pull is
  // cancelled here, and the air's acceleration drives it with the
  // pressure-gradient force: (1 + C_a) rho V Du/Dt in all.
  if (o.volume <= 0.0) return;
  const double ca = params_.added_mass_coefficient;
  const Vector3d f = (1.0 + ca) * o.fluid_force +
                     Vector3d(0.0, 0.0, (1.0 + ca) * rho_ * params_.gravity_m_s2 * o.volume);
  dBodyAddForce(o.bodies[0], f.x(), f.y(), f.z());
}

void WorldImpl::SetAirDensity(double rho) {
  // The added mass scales with the density: reset every rigid body's mass.
  rho_ = rho;
  for (Object& o : objects_) {
    if (!o.live || o.volume <= 0.0) continue;
    dMass m;
    dBodyGetMass(o.bodies[0], &m);
    m.mass = InertialMass(o);
    dBodySetMass(o.bodies[0], &m);
  }
}

void WorldImpl::ApplyAero(Object& o) {
  if (!o.aero_ok) return;
  for (size_t k = 0; k < o.elements.size(); ++k) {
    const AeroElement& e = o.elements[k];
    dBodyID b = o.bodies[e.body];
    const Matrix3d r = ToMat(dBodyGetRotation(b));
    dVector3 x, vp;
    dBodyGetRelPointPos(b, e.point.x(), e.point.y(), e.point.z(), x);
    dBodyGetRelPointVel(b, e.point.x(), e.point.y(), e.point.z(), vp);
    const Vector3d rel = air_.col(o.point_offset + static_cast<int>(k)) - ToVec(vp);
    const double speed = rel.norm();
    if (!(speed > 1e-9)) continue;
    const Vector3d d = rel / speed;
    const double qa = 0.5 * rho_ * speed * speed * e.area;
    Vector3d f = Vector3d::Zero();
    switch (e.kind) {
      case ElementKind::kPanel: {
        const Vector3d n = r * e.axis;
        const double sin_iota = std::clamp(-n.dot(d), -1.0, 1.0);
        const double iota = std::asin(sin_iota);
        const core::AeroCoefficients c = e.sharp_edged
                                             ? core::SharpEdgedFaceCoefficients(o.model, iota)
                                             : core::FacePanelCoefficients(o.model, iota);
        // Lift pushes into the face, perpendicular to the wind; at grazing
        // incidence that is -n exactly.
        Vector3d lift = -n - sin_iota * d;
        const double ln = lift.norm();
        lift = ln > 1e-12 ? Vector3d(lift / ln) : Vector3d::Zero();
        f = qa * GroundExposure(n, ToVec(x)) * (c.cd * d + c.cl * lift);
        break;
      }
      case ElementKind::kCableSegment: {
        const Vector3d axis = r * e.axis;
        const double cos_phi = std::clamp(axis.dot(d), -1.0, 1.0);
        const core::AeroCoefficients c =
            core::CrossFlowCylinderCoefficients(o.model, std::acos(cos_phi));
        // The normal force acts along the wind's component normal to the axis.
        Vector3d normal = d - cos_phi * axis;
        const double nn = normal.norm();
        Vector3d lift = Vector3d::Zero();
        if (nn > 1e-12) {
          normal /= nn;
          lift = normal - normal.dot(d) * d;
          const double ln = lift.norm();
          lift = ln > 1e-12 ? Vector3d(lift / ln) : Vector3d::Zero();
        }
        f = qa * (c.cd * d + c.cl * lift);
        break;
      }
      case ElementKind::kTable: {
        const Vector3d db = r.transpose() * d;
        const double alpha = std::atan2(db.z(), db.x());
        const double beta = std::asin(std::clamp(db.y(), -1.0, 1.0));
        const core::AeroCoefficients c = core::InterpolateAeroTable(*o.spec.aero.table, alpha, beta);
        Vector3d lift_b = db.cross(Vector3d::UnitY());
        const double ln = lift_b.norm();
        lift_b = ln > 1e-12 ? Vector3d(lift_b / ln) : Vector3d::Zero();
        f = qa * (c.cd * d + c.cl * (r * lift_b));
        const Vector3d torque = qa * o.ref_length * c.cm * (r * Vector3d::UnitY());
        dBodyAddTorque(b, torque.x(), torque.y(), torque.z());
        break;
      }
    }
    dBodyAddForceAtPos(b, f.x(), f.y(), f.z(), x[0], x[1], x[2]);
  }
}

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

void WorldImpl::NearCallback(void* data, dGeomID g1, dGeomID g2) {
  WorldImpl* w = static_cast<WorldImpl*>(data);
  const uintptr_t t1 = reinterpret_cast<uintptr_t>(dGeomGetData(g1));
  const uintptr_t t2 = reinterpret_cast<uintptr_t>(dGeomGetData(g2));
  if (t1 == t2) return;  // Ground with ground, or links of one cable.
  if (t1 == 0 && t2 == 0) return;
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
  const int max = std::min(w->params_.max_contacts_per_pair, kMaxContacts);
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
}

void WorldImpl::Step(core::FlowField& flow, double dt) {
  assert(std::isfinite(dt) && dt > 0.0);
  EnsureOdeForThisThread();
  const int n = params_.substeps_per_frame;
  const double h = dt / n;
  for (Object& o : objects_) {
    if (!o.live) continue;
    o.reset_this_frame = false;
    SaveGood(o);
  }
  SampleFlow(flow, time_s_);
  for (int s = 0; s < n; ++s) {
    if (s > 0 && params_.flow_every_substep) SampleFlow(flow, time_s_ + s * h);
    const double t_in = s * h;
    for (Object& o : objects_) {
      if (!o.live || o.remove_pending) continue;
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
    if (g_mt_collisions) {
      dSpaceCollide(space_, this, &NearCallback);
    } else {
      std::lock_guard<std::mutex> lock(CollisionMutex());
      dSpaceCollide(space_, this, &NearCallback);
    }
    if (params_.quick_step) {
      dWorldQuickStep(world_, h);
    } else {
      dWorldStep(world_, h);
    }
    dJointGroupEmpty(contacts_);
    for (Object& o : objects_) {
      if (o.live && !o.remove_pending) Guard(o);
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
    o.at_rest = o.rest_timer >= params_.rest_time_s;
  }
  if (removed) Relayout();
  time_s_ += dt;
  ++frames_;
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

void WorldImpl::Save(WorldSnapshot* s) const {
  s->time_s = time_s_;
  s->frames = frames_;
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
  }
}

bool WorldImpl::Restore(const WorldSnapshot& s, std::string* error) {
  bool same = s.generations.size() == objects_.size();
  for (size_t i = 0; same && i < objects_.size(); ++i) {
    same = s.generations[i] == (objects_[i].live ? objects_[i].generation : 0);
  }
  if (!same) {
    if (error != nullptr) *error = "snapshot was saved with a different object set";
    return false;
  }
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
  }
  time_s_ = s.time_s;
  frames_ = s.frames;
  return true;
}

bool ValidateWorldParams(const WorldParams& p, std::string* error) {
  auto fail = [&](const std::string& field, const std::string& what) {
    if (error != nullptr) *error = "physics parameter '" + field + "' " + what;
    return false;
  };
  auto positive = [&](double v, const char* f) {
    return (std::isfinite(v) && v > 0.0) ? true : fail(f, "must be finite and > 0 (got " + Num(v) + ")");
  };
  auto non_negative = [&](double v, const char* f) {
    return (std::isfinite(v) && v >= 0.0) ? true
                                          : fail(f, "must be finite and >= 0 (got " + Num(v) + ")");
  };
  auto unit = [&](double v, const char* f) {
    return (std::isfinite(v) && v >= 0.0 && v <= 1.0) ? true
                                                      : fail(f, "must be in [0, 1] (got " + Num(v) + ")");
  };
  if (!non_negative(p.gravity_m_s2, "gravity_m_s2")) return false;
  if (!positive(p.air_density_kg_m3, "air_density_kg_m3")) return false;
  if (p.substeps_per_frame < 1 || p.substeps_per_frame > 1000) {
    return fail("substeps_per_frame", "must be in 1..1000");
  }
  if (p.quick_step_iterations < 1 || p.quick_step_iterations > 10000) {
    return fail("quick_step_iterations", "must be in 1..10000");
  }
  if (!unit(p.erp, "erp") || !non_negative(p.cfm, "cfm")) return false;
  if (!unit(p.contact_erp, "contact_erp") || !non_negative(p.contact_cfm, "contact_cfm")) return false;
  if (!non_negative(p.contact_surface_layer_m, "contact_surface_layer_m")) return false;
  if (!positive(p.contact_max_correcting_vel_m_s, "contact_max_correcting_vel_m_s")) return false;
  if (!non_negative(p.bounce_velocity_m_s, "bounce_velocity_m_s")) return false;
  if (p.max_contacts_per_pair < 1 || p.max_contacts_per_pair > kMaxContacts) {
    return fail("max_contacts_per_pair", "must be in 1..32");
  }
  if (!positive(p.ground_shield_gap_m, "ground_shield_gap_m")) return false;
  if (!std::isfinite(p.added_mass_coefficient) || p.added_mass_coefficient < 0.0 ||
      p.added_mass_coefficient > 5.0) {
    return fail("added_mass_coefficient", "must be in [0, 5]");
  }
  if (!positive(p.rest_speed_m_s, "rest_speed_m_s")) return false;
  if (!positive(p.rest_angular_speed_rad_s, "rest_angular_speed_rad_s")) return false;
  if (!non_negative(p.rest_time_s, "rest_time_s")) return false;
  if (!positive(p.max_speed_m_s, "max_speed_m_s")) return false;
  if (!positive(p.max_angular_speed_rad_s, "max_angular_speed_rad_s")) return false;
  if (p.max_consecutive_resets < 0) return fail("max_consecutive_resets", "must be >= 0");
  const GroundParams& g = p.ground;
  if (!std::isfinite(g.deck_height_m)) return fail("ground.deck_height_m", "must be finite");
  if (g.finite_deck) {
    if (!g.deck_center_m.allFinite()) return fail("ground.deck_center_m", "must be finite");
    if (!positive(g.deck_size_m.x(), "ground.deck_size_m[0]")) return false;
    if (!positive(g.deck_size_m.y(), "ground.deck_size_m[1]")) return false;
    if (!positive(g.deck_thickness_m, "ground.deck_thickness_m")) return false;
    if (g.lower_ground && !(g.lower_ground_height_m <= g.deck_height_m - g.deck_thickness_m)) {
      return fail("ground.lower_ground_height_m",
                  "must be finite and at or below the underside of the deck");
    }
  }
  return true;
}

Eigen::Vector3d HookPosition(const core::AircraftType& type, const Eigen::Vector3d& position,
                             const Eigen::Quaterniond& orientation) {
  return position + orientation * type.hook_offset_m;
}

World::World(std::unique_ptr<WorldImpl> impl) : impl_(std::move(impl)) {}
World::~World() = default;

std::unique_ptr<World> World::Create(const WorldParams& params, std::string* error) {
  if (!ValidateWorldParams(params, error)) return nullptr;
  return std::unique_ptr<World>(new World(std::make_unique<WorldImpl>(params)));
}

ObjectHandle World::AddObject(const ObjectSpec& spec, std::string* error) {
  return impl_->Add(spec, error);
}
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
void World::Step(core::FlowField& flow, double dt_frame) { impl_->Step(flow, dt_frame); }
void World::DrainEvents(std::vector<PhysicsEvent>* out) {
  for (PhysicsEvent& e : impl_->events_) out->push_back(std::move(e));
  impl_->events_.clear();
}
void World::SaveState(WorldSnapshot* snapshot) const { impl_->Save(snapshot); }
bool World::RestoreState(const WorldSnapshot& snapshot, std::string* error) {
  return impl_->Restore(snapshot, error);
}
double World::time_s() const { return impl_->time_s_; }
long long World::frames() const { return impl_->frames_; }
int World::control_point_count() const { return impl_->point_count_; }
const WorldParams& World::params() const { return impl_->params_; }

}  // namespace rw::physics

// DDS samples -> site inputs (see input_validation.h).
#include "rw/server/input_validation.h"

#include <cmath>

#include "yaml_fields.h"

namespace rw::server {
namespace {

using core::Status;

Eigen::Vector3d V(const rotorwash::Vec3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Quaterniond Q(const rotorwash::Quat& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// The ICD's keys are string<64>, which hold at most 63 characters plus the
// terminator on other vendors' DDS; an empty key names nothing.
Status CheckKey(const std::string& field, const std::string& key) {
  if (key.empty()) return Status::Error(field + " must not be empty");
  return Status::Ok();
}

}  // namespace

Status ConvertAircraftState(const physics::SiteModel& model, const rotorwash::AircraftState& in,
                            physics::AircraftInput* out) {
  out->aircraft_id = KeyOf(in.aircraft_id());
  Status s = CheckKey("aircraft_id", out->aircraft_id);
  if (!s.ok()) return s;
  if (!std::isfinite(in.sim_time())) {
    return Status::Error("sim_time must be finite, got " + FormatNumber(in.sim_time()));
  }
  out->type_name = KeyOf(in.type_name());
  out->pose.position = V(in.position());
  out->pose.orientation = Q(in.orientation());
  out->pose.velocity = V(in.velocity());
  out->pose.angular_velocity = V(in.angular_velocity());
  out->gross_weight_n = in.gross_weight_n();
  out->rotor_speed_rad_s.clear();
  out->rotor_thrust_n.clear();
  // The site's validator checks the weight, the type and the rotors; a
  // speed of 0 means the catalog's (the ICD's RotorState has no "unset").
  const core::AircraftType* type = model.FindType(out->type_name);
  for (size_t i = 0; i < in.rotors().size(); ++i) {
    const rotorwash::RotorState& r = in.rotors()[i];
    const bool catalog = r.rotor_speed_rad_s() == 0.0 && type != nullptr && i < type->rotors.size();
    out->rotor_speed_rad_s.push_back(catalog ? type->rotors[i].rotor_speed_rad_s : r.rotor_speed_rad_s());
    out->rotor_thrust_n.push_back(r.thrust_n());
  }
  return physics::ValidateAircraftInput(model, *out);
}

Status ConvertObjectSpec(const physics::SiteModel& model, const rotorwash::ObjectSpec& in,
                         physics::ObjectSpec* out) {
  *out = physics::ObjectSpec{};
  out->object_id = KeyOf(in.object_id());
  Status s = CheckKey("object_id", out->object_id);
  if (!s.ok()) return s;
  switch (in.shape()) {
    case rotorwash::ShapeKind::BOX: out->shape = physics::ShapeKind::kBox; break;
    case rotorwash::ShapeKind::CYLINDER: out->shape = physics::ShapeKind::kCylinder; break;
    case rotorwash::ShapeKind::SPHERE: out->shape = physics::ShapeKind::kSphere; break;
    case rotorwash::ShapeKind::CAPSULE: out->shape = physics::ShapeKind::kCapsule; break;
    case rotorwash::ShapeKind::CABLE: out->shape = physics::ShapeKind::kCable; break;
    default:
      return Status::Error("shape " + std::to_string(static_cast<int>(in.shape())) +
                           " is not a ShapeKind (0..4)");
  }
  out->dimensions = V(in.dimensions());
  out->mass_kg = in.mass_kg();
  out->friction = in.friction();
  out->restitution = in.restitution();
  out->aero.k1 = in.aero().k1();
  out->aero.k2 = in.aero().k2();
  out->aero.cd0 = in.aero().cd0();
  out->aero.reference_area_m2 = in.aero().reference_area_m2();
  out->initial_position = V(in.initial_position());
  out->initial_orientation = Q(in.initial_orientation());
  if (in.cable_segments() > 1000000u) {
    return Status::Error("cable_segments " + std::to_string(in.cable_segments()) +
                         " is out of range");
  }
  out->cable_segments = out->shape == physics::ShapeKind::kCable
                            ? static_cast<int>(in.cable_segments())
                            : physics::ObjectSpec{}.cable_segments;
  out->attached_to = KeyOf(in.attached_to());
  return physics::ValidateSiteObject(model, *out);
}

Status ConvertEnvironment(const physics::SiteModel& model, const std::string& site_id,
                          const rotorwash::Environment& in, core::WakeEnvironment* out) {
  const std::string id = KeyOf(in.site_id());
  if (id != site_id) {
    return Status::Error("site_id \"" + id + "\" is not this site (\"" + site_id + "\")");
  }
  out->wind = V(in.wind());
  out->ship_velocity = V(in.ship_velocity());
  out->air_density_kg_m3 = in.air_density_kg_m3();
  out->deck_height_m = in.deck_height_m();
  return physics::ValidateEnvironment(model, *out);
}

Status ConvertPersonnelState(const physics::SiteModel& model, const rotorwash::PersonnelState& in,
                             physics::PersonInput* out) {
  out->person_id = KeyOf(in.person_id());
  Status s = CheckKey("person_id", out->person_id);
  if (!s.ok()) return s;
  out->feet_m = V(in.position());
  out->heading_rad = in.heading_rad();
  return physics::ValidatePersonInput(model, *out);
}

Status ConvertFlowQuery(const physics::SiteModel& model, const rotorwash::FlowQuery& in,
                        physics::FlowQueryInput* out) {
  out->query_id = KeyOf(in.query_id());
  Status s = CheckKey("query_id", out->query_id);
  if (!s.ok()) return s;
  const auto& pts = in.points();
  if (pts.size() > static_cast<size_t>(model.config().limits.max_query_points)) {
    return Status::Error("points has " + std::to_string(pts.size()) + " entries, limit " +
                         std::to_string(model.config().limits.max_query_points) +
                         " (limits.max_query_points)");
  }
  out->points.resize(3, static_cast<Eigen::Index>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) out->points.col(static_cast<Eigen::Index>(i)) = V(pts[i]);
  return physics::ValidateFlowQuery(model, *out);
}

std::string ShortMessage(const std::string& message) {
  constexpr size_t kMax = 63;  // string<64>: 63 characters and the terminator on every vendor.
  if (message.size() <= kMax) return message;
  size_t cut = message.rfind(' ', kMax - 3);
  if (cut == std::string::npos || cut < kMax / 2) cut = kMax - 3;
  return message.substr(0, cut) + "...";
}

}  // namespace rw::server

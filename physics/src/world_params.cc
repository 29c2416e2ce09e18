// Validation of the world parameters.
#include "world_impl.h"

#include <cmath>

namespace rw::physics {

core::Status ValidateWorldParams(const WorldParams& p) {
  using core::Status;
  auto fail = [](const std::string& field, const std::string& what) {
    return Status::Error("physics parameter '" + field + "' " + what);
  };
  auto positive = [&](double v, const char* f) {
    return (std::isfinite(v) && v > 0.0) ? Status::Ok()
                                         : fail(f, "must be finite and > 0 (got " + Num(v) + ")");
  };
  auto non_negative = [&](double v, const char* f) {
    return (std::isfinite(v) && v >= 0.0) ? Status::Ok()
                                          : fail(f, "must be finite and >= 0 (got " + Num(v) + ")");
  };
  auto unit = [&](double v, const char* f) {
    return (std::isfinite(v) && v >= 0.0 && v <= 1.0) ? Status::Ok()
                                                      : fail(f, "must be in [0, 1] (got " + Num(v) + ")");
  };
  if (Status s = non_negative(p.gravity_m_s2, "gravity_m_s2"); !s.ok()) return s;
  if (Status s = positive(p.air_density_kg_m3, "air_density_kg_m3"); !s.ok()) return s;
  if (p.substeps_per_frame < 1 || p.substeps_per_frame > 1000) {
    return fail("substeps_per_frame", "must be in 1..1000");
  }
  if (p.quick_step_iterations < 1 || p.quick_step_iterations > 10000) {
    return fail("quick_step_iterations", "must be in 1..10000");
  }
  if (p.iterative_island_rows < 0) return fail("iterative_island_rows", "must be >= 0 (0: none)");
  if (p.solver_threads < 1 || p.solver_threads > 256) return fail("solver_threads", "must be in 1..256");
  if (Status s = unit(p.erp, "erp"); !s.ok()) return s;
  if (Status s = non_negative(p.cfm, "cfm"); !s.ok()) return s;
  if (Status s = unit(p.contact_erp, "contact_erp"); !s.ok()) return s;
  if (Status s = non_negative(p.contact_cfm, "contact_cfm"); !s.ok()) return s;
  if (Status s = non_negative(p.contact_surface_layer_m, "contact_surface_layer_m"); !s.ok()) return s;
  if (Status s = positive(p.contact_max_correcting_vel_m_s, "contact_max_correcting_vel_m_s"); !s.ok()) {
    return s;
  }
  if (Status s = non_negative(p.bounce_velocity_m_s, "bounce_velocity_m_s"); !s.ok()) return s;
  if (p.max_contacts_per_pair < 1 || p.max_contacts_per_pair > kMaxContacts) {
    return fail("max_contacts_per_pair", "must be in 1..32");
  }
  if (p.cable_link_contacts < 1 || p.cable_link_contacts > kMaxContacts) {
    return fail("cable_link_contacts", "must be in 1..32");
  }
  if (Status s = positive(p.ground_shield_gap_m, "ground_shield_gap_m"); !s.ok()) return s;
  if (!std::isfinite(p.added_mass_coefficient) || p.added_mass_coefficient < 0.0 ||
      p.added_mass_coefficient > 5.0) {
    return fail("added_mass_coefficient", "must be in [0, 5]");
  }
  if (Status s = positive(p.rest_speed_m_s, "rest_speed_m_s"); !s.ok()) return s;
  if (Status s = positive(p.rest_angular_speed_rad_s, "rest_angular_speed_rad_s"); !s.ok()) return s;
  if (Status s = non_negative(p.rest_time_s, "rest_time_s"); !s.ok()) return s;
  if (!std::isfinite(p.sleep_load_fraction) || p.sleep_load_fraction < 0.0 ||
      p.sleep_load_fraction > 1.0) {
    return fail("sleep_load_fraction", "must be in [0, 1]");
  }
  if (!std::isfinite(p.sleep_safety_factor) || p.sleep_safety_factor < 0.0 ||
      p.sleep_safety_factor > 1.0) {
    return fail("sleep_safety_factor", "must be in [0, 1]");
  }
  if (!std::isfinite(p.sleep_support_margin_m) || p.sleep_support_margin_m < 0.0 ||
      p.sleep_support_margin_m > 0.1) {
    return fail("sleep_support_margin_m", "must be in [0, 0.1]");
  }
  if (Status s = positive(p.max_speed_m_s, "max_speed_m_s"); !s.ok()) return s;
  if (Status s = positive(p.max_angular_speed_rad_s, "max_angular_speed_rad_s"); !s.ok()) return s;
  if (p.max_consecutive_resets < 0) return fail("max_consecutive_resets", "must be >= 0");
  const GroundParams& g = p.ground;
  if (!std::isfinite(g.deck_height_m)) return fail("ground.deck_height_m", "must be finite");
  if (g.finite_deck) {
    if (!g.deck_center_m.allFinite()) return fail("ground.deck_center_m", "must be finite");
    if (Status s = positive(g.deck_size_m.x(), "ground.deck_size_m[0]"); !s.ok()) return s;
    if (Status s = positive(g.deck_size_m.y(), "ground.deck_size_m[1]"); !s.ok()) return s;
    if (Status s = positive(g.deck_thickness_m, "ground.deck_thickness_m"); !s.ok()) return s;
    if (g.lower_ground && !(g.lower_ground_height_m <= g.deck_height_m - g.deck_thickness_m)) {
      return fail("ground.lower_ground_height_m",
                  "must be finite and at or below the underside of the deck");
    }
  }
  return Status::Ok();
}

}  // namespace rw::physics

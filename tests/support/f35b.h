// The F-35B as the catalog describes it (config/aircraft/F-35B.yaml), for
// core and physics tests that cannot use the server's catalog loader.
#ifndef RW_TESTS_SUPPORT_F35B_H_
#define RW_TESTS_SUPPORT_F35B_H_

#include "rw/core/aircraft_type.h"

namespace rw::test {

// Returns the F-35B in jet-borne hover: lift fan, main nozzle, two roll
// posts, 169.0 kN, reference point at the centre of gravity.
inline core::AircraftType F35b() {
  core::AircraftType t;
  t.name = "F-35B";
  t.default_gross_weight_n = 169032.4;
  t.hook_offset_m = {0.0, 0.0, -1.5};
  auto jet = [&](const char* name, Eigen::Vector3d at, double d, double share, double temp) {
    core::JetSpec j;
    j.name = name;
    j.exit_offset_m = at;
    j.direction = {0.0, 0.0, -1.0};
    j.exit_diameter_m = d;
    j.thrust_share = share;
    j.exit_temperature_k = temp;
    t.jets.push_back(j);
  };
  jet("lift_fan", {4.0, 0.0, -1.0}, 1.27, 0.4773270, 320.0);
  jet("main_nozzle", {-4.34, 0.0, -1.2}, 0.93, 0.4295942, 1200.0);
  jet("roll_post_left", {-0.5, 2.9, -0.5}, 0.29, 0.0465394, 480.0);
  jet("roll_post_right", {-0.5, -2.9, -0.5}, 0.29, 0.0465394, 480.0);
  return t;
}

}  // namespace rw::test

#endif  // RW_TESTS_SUPPORT_F35B_H_

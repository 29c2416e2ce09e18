// The aircraft type catalog entry: rotor and lift-jet geometry and defaults
// of one type (UH-60A, CH-53E, XV-15, CH-47D, MV-22B, F-35B, AV-8B ...).
// Plain data, validated once when the catalog is loaded (server/), immutable
// afterwards; thread safe to read.
#ifndef RW_CORE_AIRCRAFT_TYPE_H_
#define RW_CORE_AIRCRAFT_TYPE_H_

#include <Eigen/Core>
#include <algorithm>
#include <numbers>
#include <string>
#include <vector>

#include "rw/core/jet.h"

namespace rw::core {

// One rotor of an aircraft type.
struct RotorSpec {
  std::string name;                                  // e.g. "main", "front", "left".
  Eigen::Vector3d hub_offset_m{0.0, 0.0, 0.0};       // Hub centre in the body frame (m) from the aircraft reference point.
  Eigen::Vector3d shaft_axis{0.0, 0.0, 1.0};         // Unit thrust direction in the body frame (up for a helicopter in hover).
  double radius_m = 0.0;                             // Blade tip radius R (m).
  double chord_m = 0.0;                              // Blade chord (m), sets the initial core radius.
  int blade_count = 0;                               // Number of blades Nb.
  double rotor_speed_rad_s = 0.0;                    // Nominal rotor speed Omega (rad/s).
  int rotation_sense = 1;                            // +1: counter-clockwise about shaft_axis (right-hand rule), -1 clockwise.
  double thrust_share = 1.0;                         // Fraction of gross weight this rotor carries in hover.
  double root_cutout = 0.0;                          // Root cut-out as a fraction of R.

  // Returns the blade-passage rate Nb Omega / (2 pi) (Hz).
  double BladePassageHz() const {
    return blade_count * rotor_speed_rad_s / (2.0 * std::numbers::pi);
  }
};

// One aircraft type of the catalog.
struct AircraftType {
  std::string name;                                  // Catalog key, e.g. "UH-60A".
  double default_gross_weight_n = 0.0;               // Default gross weight (N).
  Eigen::Vector3d hook_offset_m{0.0, 0.0, 0.0};      // Cargo hook point in the body frame (m).
  std::vector<RotorSpec> rotors;                     // Lifting rotors (may be empty if there are jets).
  std::vector<JetSpec> jets;                         // Lift jets (may be empty if there are rotors).

  // Returns the highest blade-passage rate of its rotors (Hz), 0 without rotors.
  double BladePassageHz() const {
    double f = 0.0;
    for (const RotorSpec& r : rotors) f = std::max(f, r.BladePassageHz());
    return f;
  }

  // The frame rate of a type with jets only (Hz). The jet wash is quasi-
  // steady (core/jet.h), so nothing in it sets a rate; 20 Hz, next to the
  // UH-60A's 17.2 Hz blade passage, keeps the objects' ODE sub-step (12 per
  // frame) at the size the validated rotorcraft cases use.
  static constexpr double kJetFrameRateHz = 20.0;

  // Returns the frame rate this type asks for (Hz): its blade-passage rate,
  // or kJetFrameRateHz for a type with jets only.
  double FrameRateHz() const {
    const double f = BladePassageHz();
    return f > 0.0 ? f : (jets.empty() ? 0.0 : kJetFrameRateHz);
  }
};

}  // namespace rw::core

#endif  // RW_CORE_AIRCRAFT_TYPE_H_

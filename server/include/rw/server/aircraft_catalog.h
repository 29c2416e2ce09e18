// The aircraft type catalog: one YAML file per type under a directory
// (config/aircraft/<name>.yaml), loaded and validated once at start-up into
// core::AircraftType values. Bad files give a message naming the file, the
// field and what is wrong; nothing is clamped or guessed.
//
// File format (all fields required except that a type has rotors, jets or
// both; no other keys allowed; SI units; body frame x forward, y left, z up,
// from the aircraft reference point):
//   name: UH-60A                       # must equal the file name without .yaml
//   default_gross_weight_n: 97860.9    # N, > 0
//   hook_offset_m: [0.0, 0.0, -2.6]    # cargo hook point, m
//   rotors:                            # a non-empty list, if given
//     - name: main                     # unique within the type
//       hub_offset_m: [0.0, 0.0, 0.0]  # m
//       shaft_axis: [0.0, 0.0, 1.0]    # non-zero; normalized when loaded
//       radius_m: 8.18                 # > 0
//       chord_m: 0.527                 # > 0
//       blade_count: 4                 # integer >= 1
//       rotor_speed_rad_s: 27.0        # > 0
//       rotation_sense: 1              # +1 CCW about shaft_axis (right-hand rule), -1 CW
//       thrust_share: 1.0              # in [0, 1]; rotor and jet shares of a type sum to 1 (1e-6)
//       root_cutout: 0.2               # fraction of R, in [0, 1)
//   jets:                              # lift jets (rw/core/jet.h), a non-empty list, if given
//     - name: lift_fan                 # unique within the type (rotors and jets)
//       exit_offset_m: [4.0, 0.0, -1.0]  # centre of the exit plane, m
//       direction: [0.0, 0.0, -1.0]    # exhaust flow direction; non-zero, normalized when loaded
//       exit_diameter_m: 1.3           # round exit of the same area, (0, 20] m
//       thrust_share: 0.45             # in [0, 1]
//       exit_temperature_k: 320        # [150, 2500] K
//
// Thread safety: the functions are reentrant (no shared state); they read files.
#ifndef RW_SERVER_AIRCRAFT_CATALOG_H_
#define RW_SERVER_AIRCRAFT_CATALOG_H_

#include <map>
#include <string>

#include "rw/core/aircraft_type.h"

namespace rw::server {

// Loads every <name>.yaml under dir into *out (keyed by name, replacing its
// previous content); on failure returns false and sets *error to a message
// naming the file, the field and what is wrong (*out is then unspecified).
// An empty or missing directory is an error.
bool LoadAircraftCatalog(const std::string& dir,
                         std::map<std::string, core::AircraftType>* out,
                         std::string* error);

// Loads one type by name from dir (dir/<name>.yaml) into *out; unknown names
// give an error listing the known ones; returns false and sets *error on failure.
bool LoadAircraftType(const std::string& dir, const std::string& name,
                      core::AircraftType* out, std::string* error);

// Returns the directory of the catalog: $RW_CONFIG_DIR/aircraft if
// RW_CONFIG_DIR is set and non-empty, else the source tree's config/aircraft
// (compile definition) if it exists, else /etc/rotorwashd/aircraft.
std::string DefaultAircraftDir();

}  // namespace rw::server

#endif  // RW_SERVER_AIRCRAFT_CATALOG_H_

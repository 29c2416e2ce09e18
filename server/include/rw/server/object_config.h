// Object files: the YAML object list of rotorwash-sim and of scenario files,
// loaded into validated rw::physics::ObjectSpec, and the CSV coefficient
// table of the tabulated aero option that an object names. Every error names
// the file, the object (line, index and object_id) and the field.
//
// Object YAML: a sequence of maps (or a map whose key `objects` holds that
// sequence), one per object, with the ICD ObjectSpec field names:
//   object_id: string, required (1..63 characters, unique in the file)
//   shape: BOX | CYLINDER | SPHERE | CAPSULE | CABLE, required
//   dimensions: [x, y, z] (m), required (meaning per shape: object_spec.h)
//   mass_kg: number (kg), required (cable: total mass)
//   friction: number, default 0.6
//   restitution: number in [0, 1], default 0.2
//   aero: {k1: 2.0, k2: 2.0, cd0: 0.01, reference_area_m2: 0 (= from geometry),
//          cp_separated: -0.6 (suction on flat faces in grazing flow),
//          table: path of a coefficient table, relative to the YAML file; default none}
//   initial_position: [x, y, z] (m, site frame), required except for a cable
//          with attached_to (it hangs from the hook); a free cable's top end
//   initial_orientation: [w, x, y, z], default [1, 0, 0, 0]; for a cable the
//          rotation that tilts it from hanging straight down
//   cable_segments: integer, default 20 (cable only)
//   attached_to: aircraft_id, default "" (cable only; "aircraft" in rotorwash-sim)
// Unknown fields are errors (they are usually typos).
//
// Coefficient table (CSV): a header line `alpha_deg,beta_deg,cl,cd,cm`, then
// one line per grid node; blank lines and lines starting with '#' are
// ignored. The nodes must form a complete grid with alpha from -180 to 180
// deg and beta from -90 to 90 deg (or a single beta value), in any order.
//
// Thread safety: the functions are reentrant (no shared state).
#ifndef RW_SERVER_OBJECT_CONFIG_H_
#define RW_SERVER_OBJECT_CONFIG_H_

#include <string>
#include <vector>

#include "rw/core/aero_coefficients.h"
#include "rw/physics/object_spec.h"

namespace rw::server {

// Parses the object YAML in text (source names it in messages; base_dir
// resolves relative table paths). On success appends validated specs to
// *specs and returns true; otherwise returns false, sets *error and leaves
// *specs unchanged.
bool ParseObjectConfig(const std::string& text, const std::string& source,
                       const std::string& base_dir, std::vector<physics::ObjectSpec>* specs,
                       std::string* error);

// Reads and parses an object YAML file (see ParseObjectConfig); table paths
// are relative to the file's directory.
bool LoadObjectConfig(const std::string& path, std::vector<physics::ObjectSpec>* specs,
                      std::string* error);

// Parses a coefficient table in CSV text (source names it in messages).
// On success fills *table (validated) and returns true; otherwise sets *error.
bool ParseAeroTable(const std::string& text, const std::string& source, core::AeroTable* table,
                    std::string* error);

// Reads and parses a coefficient table file (see ParseAeroTable).
bool LoadAeroTableFile(const std::string& path, core::AeroTable* table, std::string* error);

}  // namespace rw::server

#endif  // RW_SERVER_OBJECT_CONFIG_H_

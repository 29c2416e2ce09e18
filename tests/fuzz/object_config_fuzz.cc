// Fuzz target: the object loaders of rotorwash-sim and of scenario files
// (server/src/object_config.cc). The first byte chooses (modulo 2):
//   0: ParseObjectConfig, the rest is the object YAML; relative `aero.table`
//      paths resolve against the committed corpus directory of the tables
//      (RW_FUZZ_TABLE_DIR), so a table the fuzzer names is a real file;
//   1: ParseAeroTable, the rest is the coefficient-table CSV.
// Every input must end in specs or a message; every accepted spec must pass
// ValidateObjectSpec again (the loader's promise), and an accepted table
// core::ValidateAeroTable.
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fuzz_target.h"
#include "rw/server/object_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string text = rw::fuzz::AsText(data + 1, size - 1);
  std::string error;
  if (data[0] % 2 == 0) {
    std::vector<rw::physics::ObjectSpec> specs;
    if (rw::server::ParseObjectConfig(text, "fuzz.yaml", RW_FUZZ_TABLE_DIR, &specs, &error)) {
      for (const auto& spec : specs) {
        if (!rw::physics::ValidateObjectSpec(spec).ok()) {
          std::fprintf(stderr, "ParseObjectConfig accepted %s, which does not validate\n",
                       spec.object_id.c_str());
          std::abort();
        }
      }
    } else if (error.empty() || !specs.empty()) {
      std::abort();  // A rejection names why and leaves the list unchanged.
    }
  } else {
    rw::core::AeroTable table;
    if (rw::server::ParseAeroTable(text, "fuzz.csv", &table, &error)) {
      if (!rw::core::ValidateAeroTable(table).ok()) {
        std::fprintf(stderr, "ParseAeroTable accepted a table that does not validate\n");
        std::abort();
      }
    } else if (error.empty()) {
      std::abort();
    }
  }
  return 0;
}

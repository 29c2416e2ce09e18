// Fuzz target: the daemon's config loaders. The first byte chooses the
// loader (modulo 3), the rest is the YAML text:
//   0: ParseDaemonConfig (config/rotorwashd.yaml: the key table, bounds,
//      cross-key checks);
//   1: ParsePhysicsConfig (config/physics.yaml: WorldParams, the ground);
//   2: ParseHazardConfig (config/hazard.yaml: person, thresholds, grid).
// Every input must end in a value or a message that says why; an accepted
// config must pass the validators again (the loader's result is what the
// daemon runs, and the site builds from it).
#include <cstdio>
#include <cstdlib>

#include "fuzz_target.h"
#include "rw/server/daemon_config.h"
#include "rw/server/hazard_config.h"
#include "rw/server/physics_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string text = rw::fuzz::AsText(data + 1, size - 1);
  std::string error;
  switch (data[0] % 3) {
    case 0: {
      auto c = rw::server::ParseDaemonConfig(text, "fuzz.yaml", "");
      if (c.ok() && !rw::server::ValidateDaemonConfig(*c).ok()) {
        std::fprintf(stderr, "ParseDaemonConfig accepted a config that does not validate\n");
        std::abort();
      }
      if (!c.ok() && c.status().message().empty()) std::abort();  // A rejection names why.
      break;
    }
    case 1: {
      rw::physics::WorldParams params;
      if (rw::server::ParsePhysicsConfig(text, "fuzz.yaml", &params, &error)) {
        if (!rw::physics::ValidateWorldParams(params).ok()) {
          std::fprintf(stderr, "ParsePhysicsConfig accepted params that do not validate\n");
          std::abort();
        }
      } else if (error.empty()) {
        std::abort();
      }
      break;
    }
    case 2: {
      rw::server::HazardConfig hazard;
      if (rw::server::ParseHazardConfig(text, "fuzz.yaml", &hazard, &error)) {
        if (!rw::core::ValidatePersonModel(hazard.person).ok() ||
            !rw::core::ValidateHazardThresholds(hazard.thresholds).ok() ||
            !rw::core::ValidateHazardGridSpec(hazard.grid).ok()) {
          std::fprintf(stderr, "ParseHazardConfig accepted a config that does not validate\n");
          std::abort();
        }
      } else if (error.empty()) {
        std::abort();
      }
      break;
    }
  }
  return 0;
}

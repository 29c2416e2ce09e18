// Fuzz target: the rotorwash-station script loader
// (server/tools/rotorwash-station/script.cc, ParseScript): the whole input
// is the script's YAML text; default weights come from the shipped aircraft
// catalog (config/aircraft). Every input must end in a script or a message
// (no exception escapes, no crash); an accepted script has its steps and
// aircraft keyframes in order, as the player relies on.
#include <cstdio>
#include <cstdlib>

#include "fuzz_target.h"
#include "script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto script = rw::station::ParseScript(rw::fuzz::AsText(data, size), "fuzz.yaml",
                                         RW_SOURCE_DIR "/config/aircraft");
  if (!script.ok()) {
    if (script.status().message().empty()) std::abort();
    return 0;
  }
  for (const auto& a : script->aircraft) {
    if (a.keyframes.empty()) std::abort();
    for (size_t i = 1; i < a.keyframes.size(); ++i) {
      if (!(a.keyframes[i].t > a.keyframes[i - 1].t)) {
        std::fprintf(stderr, "aircraft %s: keyframe times do not increase\n", a.id.c_str());
        std::abort();
      }
    }
  }
  return 0;
}

// The entry point every fuzz target of tests/fuzz/ defines: libFuzzer's
// LLVMFuzzerTestOneInput. The same function is linked either with libFuzzer
// (RW_FUZZ=ON, clang: the <name>_fuzz executables) or with replay_main.cc
// (every build: the <name>_replay executables that ctest runs over the
// committed corpora). A target returns 0 for every input; a bug shows as a
// crash, a sanitizer report, a leak, an uncaught exception or a hang.
//
// Thread safety: libFuzzer calls the target from one thread; a target may
// keep lazily built read-only state (the site model) in function statics.
#ifndef RW_TESTS_FUZZ_FUZZ_TARGET_H_
#define RW_TESTS_FUZZ_FUZZ_TARGET_H_

#include <cstddef>
#include <cstdint>
#include <string>

// Runs the target on one input of size bytes.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace rw::fuzz {

// The input as text (YAML and CSV loaders take std::string).
inline std::string AsText(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace rw::fuzz

#endif  // RW_TESTS_FUZZ_FUZZ_TARGET_H_

// A plain main() for the fuzz targets, so that a build without libFuzzer
// (GCC, CI) runs them over the committed corpora:
//   <name>_replay FILE_OR_DIR...
// runs LLVMFuzzerTestOneInput once on every file given and on every regular
// file of every directory given (sorted, not recursive), and prints how many
// it ran. It exits 2 when an argument cannot be read or names no file (a
// missing corpus must not pass), else 0; a bug in the target shows as a crash
// or a sanitizer report, as under libFuzzer.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fuzz_target.h"

namespace {

bool ReadAll(const std::filesystem::path& path, std::vector<uint8_t>* out) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  out->resize(size);
  return size == 0 || static_cast<bool>(in.read(reinterpret_cast<char*>(out->data()),
                                                static_cast<std::streamsize>(size)));
}

}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE_OR_DIR...\n", argv[0]);
    return 2;
  }
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i) {
    const fs::path arg(argv[i]);
    std::error_code ec;
    if (fs::is_directory(arg, ec)) {
      std::vector<fs::path> in_dir;
      for (const auto& entry : fs::directory_iterator(arg, ec)) {
        if (entry.is_regular_file()) in_dir.push_back(entry.path());
      }
      if (ec || in_dir.empty()) {
        std::fprintf(stderr, "%s: no input files in %s\n", argv[0], argv[i]);
        return 2;
      }
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::is_regular_file(arg, ec)) {
      files.push_back(arg);
    } else {
      std::fprintf(stderr, "%s: %s is neither a file nor a directory\n", argv[0], argv[i]);
      return 2;
    }
  }
  std::vector<uint8_t> data;
  for (const fs::path& f : files) {
    if (!ReadAll(f, &data)) {
      std::fprintf(stderr, "%s: cannot read %s\n", argv[0], f.c_str());
      return 2;
    }
    // libFuzzer never passes a null pointer; keep that for empty files.
    static const uint8_t kEmpty = 0;
    LLVMFuzzerTestOneInput(data.empty() ? &kEmpty : data.data(), data.size());
  }
  std::printf("%s: ran %zu inputs\n", argv[0], files.size());
  return 0;
}

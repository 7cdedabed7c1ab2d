// libFuzzer: the folder `stsopt verify` reads, solution.json and trajectory.csv in one input
// (fuzz/reader_entry_points.h), written to a private folder that lives as long as the process.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "reader_entry_points.h"

namespace {

struct PrivateDirectory {
  PrivateDirectory() {
    const char* tmp = std::getenv("TMPDIR");
    path = std::string(tmp != nullptr ? tmp : "/tmp") + "/stsopt-fuzz-XXXXXX";
    if (mkdtemp(path.data()) == nullptr) std::abort();
  }
  // libFuzzer ends a timed run with exit(), which runs this.
  ~PrivateDirectory() { std::filesystem::remove_all(path); }
  std::string path;
};

const std::string& FuzzDirectory() {
  static const PrivateDirectory directory;
  return directory.path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  stsopt::fuzz::ReadSolutionDirectory(std::string(reinterpret_cast<const char*>(data), size),
                                      FuzzDirectory());
  return 0;
}

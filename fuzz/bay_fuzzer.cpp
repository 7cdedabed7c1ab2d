// libFuzzer: a bay file's text (fuzz/reader_entry_points.h).
#include <cstddef>
#include <cstdint>
#include <string>

#include "reader_entry_points.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  stsopt::fuzz::ReadBayText(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}

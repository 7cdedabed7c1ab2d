// The SHA-256 wrapper against a published example and against what sha256sum prints.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "util/sha256.h"

namespace stsopt {
namespace {

// What coreutils' sha256sum prints for `bytes` (written to a temporary file first).
std::string Sha256sumOf(const std::string& bytes) {
  char name[] = "/tmp/stsopt_sha256_XXXXXX";
  const int fd = mkstemp(name);
  if (fd < 0) return "mkstemp failed";
  FILE* file = fdopen(fd, "wb");
  std::fwrite(bytes.data(), 1, bytes.size(), file);
  std::fclose(file);
  FILE* pipe = popen(("sha256sum " + std::string(name)).c_str(), "r");
  char digest[65] = {};
  const size_t read = pipe ? std::fread(digest, 1, 64, pipe) : 0;
  if (pipe) pclose(pipe);
  std::remove(name);
  return read == 64 ? std::string(digest) : "sha256sum failed";
}

// FIPS 180-4's one-block example ("abc"), as published.
TEST(Sha256, MatchesThePublishedExample) {
  EXPECT_EQ(util::Sha256Hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

// Empty, text, bytes with NUL and high bits (the whole string is hashed, not up to a NUL), and
// a multi-block CSV-like text.
TEST(Sha256, AgreesWithSha256sum) {
  std::string csv = "t,x,z\n";
  for (int i = 0; i < 200; ++i) csv += std::to_string(i * 0.01) + ",1.5,-2.25\n";
  const std::string inputs[] = {"", "trajectory.csv\n", std::string("a\0b\xff\x80z", 6), csv};
  for (const std::string& bytes : inputs) {
    EXPECT_EQ(util::Sha256Hex(bytes), Sha256sumOf(bytes)) << bytes.size() << " bytes";
  }
}

}  // namespace
}  // namespace stsopt

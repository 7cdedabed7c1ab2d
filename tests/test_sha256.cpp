// SHA-256 against the FIPS 180-4 examples and sha256sum, across the padding's edge cases.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "util/sha256.h"

namespace stsopt {
namespace {

TEST(Sha256, MatchesTheStandardsExamples) {
  EXPECT_EQ(util::Sha256Hex(""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(util::Sha256Hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(util::Sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(util::Sha256Hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Lengths around the block (64) and the padding limit (56): what sha256sum says.
TEST(Sha256, AgreesWithSha256sumAroundTheBlockEdges) {
  for (size_t size : {55u, 56u, 57u, 63u, 64u, 65u, 119u, 120u, 127u, 128u, 1000u}) {
    std::string text(size, ' ');
    for (size_t i = 0; i < size; ++i) text[i] = static_cast<char>('!' + (i * 7) % 90);
    char name[] = "/tmp/stsopt_sha256_XXXXXX";
    const int fd = mkstemp(name);
    ASSERT_GE(fd, 0);
    FILE* file = fdopen(fd, "wb");
    std::fwrite(text.data(), 1, text.size(), file);
    std::fclose(file);
    FILE* pipe = popen(("sha256sum " + std::string(name)).c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char digest[65] = {};
    ASSERT_EQ(std::fread(digest, 1, 64, pipe), 64u);
    pclose(pipe);
    std::remove(name);
    EXPECT_EQ(util::Sha256Hex(text), std::string(digest)) << size << " bytes";
  }
}

}  // namespace
}  // namespace stsopt

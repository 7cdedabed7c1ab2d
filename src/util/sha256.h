// SHA-256 (FIPS 180-4) by OpenSSL's libcrypto, to tie trajectory.csv to the solution.json it
// belongs to: the same digest `sha256sum` prints, so anyone can check a pair without stsopt.
#pragma once

#include <string>

namespace stsopt::util {

// The digest of `bytes` as 64 lowercase hex digits.
std::string Sha256Hex(const std::string& bytes);

}  // namespace stsopt::util

// The seed of the tests' random cases: every test that draws random cases starts from a
// fixed default of its own, and the environment variable FUZZYNAV_SEED (a decimal integer)
// replaces it, e.g. `FUZZYNAV_SEED=7 ctest --preset release -R Shape`. One variable for
// every test; README.md, "Tests".
#pragma once

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace fuzzynav_test {

/// FUZZYNAV_SEED when it is set, `fallback` otherwise. A value that is not a decimal
/// integer stops the test program with a message rather than run with some other seed.
inline std::uint64_t seed(std::uint64_t fallback) {
  const char* s = std::getenv("FUZZYNAV_SEED");
  if (s == nullptr) return fallback;
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(s, &end, 10);
  if (end == s || *end != '\0' || errno == ERANGE || *s == '-') {
    std::fprintf(stderr, "FUZZYNAV_SEED='%s' is not a decimal integer in [0, 2^64)\n", s);
    std::abort();
  }
  return static_cast<std::uint64_t>(value);
}

}  // namespace fuzzynav_test

// libFuzzer entry point of the fll harness; the body is fuzz::fuzz_fll (targets.cpp).

#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::fuzz_fll(data, size);
}

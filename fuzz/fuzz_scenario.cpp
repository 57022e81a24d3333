// libFuzzer entry point of the scenario harness; the body is fuzz::fuzz_scenario (targets.cpp).

#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::fuzz_scenario(data, size);
}

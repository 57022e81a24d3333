// libFuzzer entry point of the function harness; the body is fuzz::fuzz_function (targets.cpp).

#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::fuzz_function(data, size);
}

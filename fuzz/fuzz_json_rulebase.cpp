// libFuzzer entry point of the json_rulebase harness; the body is fuzz::fuzz_json_rulebase
// (targets.cpp).

#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::fuzz_json_rulebase(data, size);
}

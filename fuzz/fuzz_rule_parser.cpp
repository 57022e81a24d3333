// libFuzzer entry point of the rule_parser harness; the body is fuzz::fuzz_rule_parser
// (targets.cpp).

#include <cstddef>
#include <cstdint>

#include "targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::fuzz_rule_parser(data, size);
}

#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>

namespace bench {

/// Registers, per engine, fuzzynav exact, fuzzynav at fuzzylite's resolution,
/// fuzzylite, and fuzzynav's batch evaluation at 1 and 2 threads.
void register_inference_benchmarks();

/// Registers one UAV simulation step (fig9a), the Figure-9 set and every
/// shipped scenario.
void register_uav_benchmarks();

/// Per engine: max absolute errors against a reference sampled at
/// `reference_resolution` over the first `samples` inputs, and heap
/// allocations per evaluation. Not timed.
nlohmann::json accuracy_report(std::size_t samples, int reference_resolution);

}  // namespace bench

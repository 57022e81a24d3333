#pragma once

#include <cstdint>

namespace bench {

/// Heap allocations (every replaced `operator new` of this binary, all threads)
/// since the program started.
std::uint64_t allocations() noexcept;

}  // namespace bench

#pragma once
// Counts the allocations of a test executable: link alloc_counter.cpp into it (it replaces the
// global operator new/delete with malloc/free and counts every new), then compare allocations()
// before and after the code that must not allocate.

namespace uav_test {

/// Calls of the global operator new so far.
long allocations() noexcept;

}  // namespace uav_test

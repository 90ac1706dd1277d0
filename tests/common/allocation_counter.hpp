#pragma once
// Heap allocations made by this process so far; counted by allocation_counter.cpp, which a
// test executable lists among its sources.

namespace tacit::testing {
long allocation_count();
}  // namespace tacit::testing

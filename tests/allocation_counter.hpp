#pragma once
// Counts the global operator new calls of a test or benchmark binary that links
// naowalk_allocation_counter, to check that a hot path never allocates.

namespace naowalk::testing {

// Number of global operator new calls so far (all forms, nothrow too, are replaced in
// allocation_counter.cpp).
long AllocationCount();

}  // namespace naowalk::testing

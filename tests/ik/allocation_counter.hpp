#pragma once
// Counts global operator new calls in the ik test binary, to check that solves never allocate.

namespace naowalk::testing {

// Number of global operator new calls so far (replaced in allocation_counter.cpp).
long AllocationCount();

}  // namespace naowalk::testing

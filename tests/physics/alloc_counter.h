// The one counting replacement of the global allocation functions in physics_tests
// (defined in alloc_counter_test.cpp). Tests compare counts before and after a step loop.
#pragma once

namespace hudsim::test {

// Calls of the global operator new / new[] in this program so far.
long allocation_count();

}  // namespace hudsim::test

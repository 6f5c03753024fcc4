#pragma once
// Test instrumentation: a test binary that links fullback_test_counting_new has the global
// operator new / new[] (plain and nothrow) and operator delete / delete[] (plain and sized)
// replaced by malloc/free versions that count every allocation. The "allocates nothing once
// warm" tests read the count before and after the code under test.

namespace fullback::test {

/// Allocations by operator new in all threads since the program started.
long new_calls();

/// Allocations by operator new in the calling thread since it started.
long thread_new_calls();

}  // namespace fullback::test

#pragma once
// A malloc counter for the "never allocates" tests (tests/mpc/no_allocation_test.cpp,
// tests/sim/link_no_allocation_test.cpp): counting_malloc.cpp interposes glibc's malloc family,
// so Eigen's aligned_malloc and operator new are counted too. While g_counting is true every
// allocation in the process adds one to g_allocations. Link counting_malloc.cpp into the test
// binary; not for the sanitizer build, whose allocator owns malloc.

#include <atomic>

extern std::atomic<bool> g_counting;
extern std::atomic<long> g_allocations;

/// A dynamic Eigen allocation under Eigen's guard: aborts in a binary compiled with
/// EIGEN_RUNTIME_NO_MALLOC and assertions on (the check that the guard is live there).
void allocate_under_eigen_guard();

// The interposed malloc family of counting_malloc.hpp (each call counts when counting is on and
// forwards to glibc's own implementation), and the Eigen guard's probe.

#include "counting_malloc.hpp"

#include <Eigen/Core>
#include <cstddef>
#include <cstdio>

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);
}

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

namespace {
void count() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
}
}  // namespace

extern "C" {
void* malloc(size_t n) {
  count();
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t m) {
  count();
  return __libc_calloc(n, m);
}
void* realloc(void* p, size_t n) {
  count();
  return __libc_realloc(p, n);
}
void* memalign(size_t a, size_t n) {
  count();
  return __libc_memalign(a, n);
}
int posix_memalign(void** out, size_t a, size_t n) {
  count();
  *out = __libc_memalign(a, n);
  return *out ? 0 : 12;
}
void* aligned_alloc(size_t a, size_t n) {
  count();
  return __libc_memalign(a, n);
}
void free(void* p) { __libc_free(p); }
}

// In the test binary's own compilation, with its EIGEN_RUNTIME_NO_MALLOC.
void allocate_under_eigen_guard() {
  Eigen::internal::set_is_malloc_allowed(false);
  Eigen::VectorXd v(64);
  v.setOnes();
  std::printf("%g\n", v.sum());
}

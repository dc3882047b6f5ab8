// Truth checked here: ActiveSetSolver::solve() performs no heap allocation after setup(),
// counted two independent ways: (1) Eigen's own guard, EIGEN_RUNTIME_NO_MALLOC with
// set_is_malloc_allowed(false), which asserts inside any Eigen allocation (this binary compiles
// the solver's sources itself with that macro and with assertions on, so every Eigen function
// in it carries the check: no ODR mix with the library build); (2) a replacement global
// operator new that counts every call (std::vector, std::string, ... anything not Eigen).
// Two sanity tests show each detector fires on a real allocation, so a zero count means
// something. Problems: the MPC-like family at N = 5, 20 and random QPs (adds, drops, equalities,
// infeasible and iteration-limit exits), all at the sizes given to setup().

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test must be compiled with EIGEN_RUNTIME_NO_MALLOC (see tests/qp/CMakeLists.txt)"
#endif

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "formation/qp/active_set_solver.hpp"
#include "qp_test_problems.hpp"

// ---- Counting replacement of the global allocation functions (this binary only).
namespace {
std::atomic<long> g_new_calls{0};

void* counted_alloc(std::size_t size) {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  void* p = std::malloc(size > 0 ? size : 1);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void* counted_aligned_alloc(std::size_t size, std::align_val_t align) {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  void* p = nullptr;
  const std::size_t a = std::max(static_cast<std::size_t>(align), sizeof(void*));
  if (posix_memalign(&p, a, size > 0 ? size : 1) != 0) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) { return counted_alloc(size); }
void* operator new[](std::size_t size) { return counted_alloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try { return counted_alloc(size); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try { return counted_alloc(size); } catch (...) { return nullptr; }
}
void* operator new(std::size_t size, std::align_val_t align) {
  return counted_aligned_alloc(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return counted_aligned_alloc(size, align);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace formation::qp {
namespace {

// Solves with both detectors armed; returns the number of operator new calls during solve().
long guarded_solve(ActiveSetSolver& solver, const QpProblem& qp, QpSolution& sol,
                   QpStatus& status) {
  const long before = g_new_calls.load();
  Eigen::internal::set_is_malloc_allowed(false);
  status = solver.solve(qp, sol);
  Eigen::internal::set_is_malloc_allowed(true);
  return g_new_calls.load() - before;
}

TEST(qpNoMalloc, CounterSeesOperatorNew) {
  const long before = g_new_calls.load();
  int* volatile p = new int(3);
  delete p;
  EXPECT_EQ(g_new_calls.load() - before, 1);
}

TEST(qpNoMallocDeathTest, EigenGuardFiresOnAllocation) {
  EXPECT_DEATH(
      {
        Eigen::internal::set_is_malloc_allowed(false);
        Eigen::VectorXd v(1000);
        v.setZero();
      },
      "heap allocation is forbidden");
}

TEST(qpNoMalloc, MpcLikeSolvesDoNotAllocate) {
  std::mt19937_64 rng(3);
  for (int horizon : {5, 20}) {
    const int n = 2 * horizon;
    const int m = horizon - 1;
    ActiveSetSolver solver;
    solver.setup(n, m);
    QpSolution sol;
    sol.resize(n, m);
    for (int k = 0; k < 100; ++k) {
      const QpProblem qp = testutil::mpc_like_qp(rng, horizon, k % 2 == 1);
      QpStatus status;
      EXPECT_EQ(guarded_solve(solver, qp, sol, status), 0) << "N " << horizon << " #" << k;
      EXPECT_EQ(status, QpStatus::kOptimal);
    }
  }
}

TEST(qpNoMalloc, RandomSolvesAndEarlyExitsDoNotAllocate) {
  std::mt19937_64 rng(4);
  const int n = 25;
  const int m = 40;
  ActiveSetSolver solver;
  solver.setup(n, m);
  ActiveSetSolver capped(QpSettings{3});
  capped.setup(n, m);
  QpSolution sol;
  sol.resize(n, m);
  int optimal = 0, limited = 0, infeasible = 0;
  for (int k = 0; k < 200; ++k) {
    QpProblem qp = testutil::random_qp(rng, n, m);
    if (k % 10 == 9) qp.lb(0) = qp.ub(0) + 1.0;  // crossed sides
    if (k % 10 == 8) {                           // contradictory rows
      qp.C.row(0) = qp.C.row(1);
      qp.cl(0) = 1.0;
      qp.cu(0) = 2.0;
      qp.cl(1) = 3.0;
      qp.cu(1) = 4.0;
    }
    QpStatus status;
    EXPECT_EQ(guarded_solve(solver, qp, sol, status), 0) << "#" << k;
    optimal += status == QpStatus::kOptimal;
    infeasible += status == QpStatus::kInfeasible;
    EXPECT_EQ(guarded_solve(capped, qp, sol, status), 0) << "capped #" << k;
    limited += status == QpStatus::kIterationLimit;
  }
  EXPECT_GE(optimal, 150);
  EXPECT_GE(infeasible, 40);
  EXPECT_GE(limited, 100);
  QpProblem bad = testutil::random_qp(rng, n, m);
  bad.H(0, 0) = -1.0;
  QpStatus status;
  EXPECT_EQ(guarded_solve(solver, bad, sol, status), 0);
  EXPECT_EQ(status, QpStatus::kNumericalError);
}

}  // namespace
}  // namespace formation::qp

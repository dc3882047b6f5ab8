#include "heap_pages.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace formation {
namespace {
// Reachable for the process's life, so leak checkers do not report it.
void* heap_spacer = nullptr;
}  // namespace

void prefer_huge_page_heap() {
// Not under AddressSanitizer, whose allocator does not use glibc's heap.
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE) && !defined(__SANITIZE_ADDRESS__)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  constexpr std::size_t kProbe = std::size_t{64} << 10;  // above every cache glibc keeps freed
  // Large blocks (HDF5's cache and file image, the records) from the heap instead of fresh
  // mmaps of their own, so that they sit on the huge pages too; the heap grows in 16 MiB steps
  // and is never trimmed.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 64 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
  // Where the heap's free top starts: a block no free list holds comes from there, and freed
  // it merges back.
  void* volatile probe = std::malloc(kProbe);  // volatile: the pair is not optimized away
  if (probe == nullptr) return;
  const auto top = reinterpret_cast<std::uintptr_t>(probe);
  std::free(probe);
  const std::uintptr_t first = (top + kHugePage - 1) & ~(kHugePage - 1);
  // A huge page backs only a whole aligned 2 MiB range none of whose 4 KiB pages was written.
  // A spacer block up to just below the first boundary (kept, never touched: no memory) grows
  // the heap and leaves glibc's next write, the new top's header, on the page before it.
  constexpr std::uintptr_t kHeaderRoom = 64;
  heap_spacer = std::malloc(first - top > kHeaderRoom ? first - top - kHeaderRoom : 0);
  const std::uintptr_t last = reinterpret_cast<std::uintptr_t>(sbrk(0)) & ~(kHugePage - 1);
  // Best effort: a kernel without THP refuses, and the heap keeps its 4 KiB pages.
  if (last > first) (void)madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

}  // namespace formation

#include "heap_pages.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace formation {
namespace {
// Kept for the process's life (reachable, so leak checkers do not report them); never written,
// so they cost address space only.
void* volatile heap_probe = nullptr;  // volatile: the compiler may not drop the allocations
void* volatile heap_spacer = nullptr;
}  // namespace

// Not under AddressSanitizer, whose allocator does not use glibc's heap.
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE) && !defined(__SANITIZE_ADDRESS__)
void prefer_huge_page_heap() {
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  // Large blocks (the records, the result file's metadata, HDF5's cache when reading) from
  // the heap instead of fresh mmaps of their own, so that they sit on the huge pages too; the
  // heap grows in 16 MiB steps and is never trimmed.
  if (mallopt(M_MMAP_THRESHOLD, 32 << 20) != 1 || mallopt(M_TRIM_THRESHOLD, 64 << 20) != 1 ||
      mallopt(M_TOP_PAD, 16 << 20) != 1) {
    return;
  }
  // A block larger than any freed one comes from the heap's top (growing the heap); the top
  // then starts right after it, where glibc has just written the top's header.
  heap_probe = std::malloc(kHugePage);
  const auto probe = reinterpret_cast<std::uintptr_t>(heap_probe);
  const auto brk_end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (heap_probe == nullptr || probe > brk_end) return;  // not from the heap: leave it be
  const std::uintptr_t top = probe + malloc_usable_size(heap_probe);
  // A huge page backs only a whole aligned 2 MiB range none of whose 4 KiB pages was written:
  // from the first boundary clear of the top's header to the heap's end.
  constexpr std::uintptr_t kHeaderRoom = 64;
  const std::uintptr_t first = (top + kHeaderRoom + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = brk_end & ~(kHugePage - 1);
  if (last <= first) return;
  // Best effort: a kernel without THP refuses, and the heap keeps its 4 KiB pages.
  if (madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) != 0) return;
  // A spacer up to just below the boundary leaves glibc's next header write on the page
  // before it, and the next allocations on the huge pages.
  heap_spacer = std::malloc(first - top - kHeaderRoom);
}
#else
void prefer_huge_page_heap() {}
#endif

}  // namespace formation

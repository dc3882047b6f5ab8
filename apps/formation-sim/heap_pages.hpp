#pragma once
// The process's heap on transparent huge pages (docs/performance.md, "The process").

namespace formation {

/// Lets glibc serve every allocation below 32 MiB from one heap that grows in 16 MiB steps and is
/// not trimmed, and asks the kernel to back that heap with transparent huge pages
/// (madvise(MADV_HUGEPAGE); a no-op where THP is off). Call first in main. Where a page fault
/// is expensive (a virtual machine with software paging: ~16 us per 4 KiB fault measured here)
/// the ~900 faults of a run cost more than the run's arithmetic; 2 MiB pages take them to ~200.
/// Changes where memory comes from, never a value.
void prefer_huge_page_heap();

}  // namespace formation

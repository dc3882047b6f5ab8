#pragma once
// HDF5's exit-time cleanup, skipped (docs/performance.md, "The process").

namespace formation {

/// Asks HDF5 not to free its state when the process exits (H5dont_atexit): that cleanup costs
/// ~0.9 million instructions, a quarter of a millisecond on every formation-sim process that
/// reads a result file (compare, diff, golden), and frees memory the kernel reclaims anyway.
/// Safe because formation-sim never leaves HDF5 a file to flush: a result is encoded without
/// HDF5 (src/io/hdf5_image.hpp) and written with POSIX calls, and HDF5 opens files read-only.
/// Call before the first HDF5 call.
/// Under the sanitizers the cleanup runs as before, so their leak check sees it.
void skip_hdf5_cleanup_at_exit();

}  // namespace formation

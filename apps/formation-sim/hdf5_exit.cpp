#include "hdf5_exit.hpp"

#include <hdf5.h>

namespace formation {

#if defined(__SANITIZE_ADDRESS__)
void skip_hdf5_cleanup_at_exit() {}
#else
void skip_hdf5_cleanup_at_exit() {
  // Best effort: a failure (the library already initialised) leaves the cleanup in place.
  (void)H5dont_atexit();
}
#endif

}  // namespace formation

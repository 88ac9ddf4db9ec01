// Process settings (see process_tuning.hpp).
#include "turf/core/process_tuning.hpp"

#include <malloc.h>

#include <cstdlib>

namespace turf::core {

void tuneProcessForRendering() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
}

}  // namespace turf::core

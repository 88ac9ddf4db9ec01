// Allocator settings (see allocator.hpp).
#include "turf/core/allocator.hpp"

#include <malloc.h>

namespace turf::core {

void keepFrameBuffersMapped() {
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
}

}  // namespace turf::core

#include "heap_policy.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace vkphong::viewer {

void keepLargeAllocationsMapped() {
#if defined(__GLIBC__)
    // Setting the threshold also turns glibc's dynamic adjustment of it off.
    ::mallopt(M_MMAP_THRESHOLD, int(kMappedAllocationBytes));
#endif
}

}  // namespace vkphong::viewer

// The viewer's malloc policy: after a large block was freed, the next large block (a
// smaller window's image) still gets its own mmap instead of a place in the heap,
// whose holes would stay resident (docs/performance.md, the resize soak).
#include "heap_policy.h"

#include <gtest/gtest.h>
#include <malloc.h>

namespace vkphong::viewer {
namespace {

TEST(HeapPolicy, aLargeBlockAfterALargerFreedOneIsStillMapped) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's allocator replaces glibc's malloc";
#endif
    keepLargeAllocationsMapped();
    void* big = std::malloc(4u << 20);  // a 1280 x 720 image's worth
    ASSERT_NE(big, nullptr);
    std::free(big);  // glibc's default raises its mmap threshold past 4 MiB here
    const auto before = mallinfo2().hblks;
    void* smaller = std::malloc(1446400);  // an 800 x 450 image
    ASSERT_NE(smaller, nullptr);
    EXPECT_EQ(mallinfo2().hblks, before + 1);
    std::free(smaller);
}

}  // namespace
}  // namespace vkphong::viewer

// The executables' operator new puts big blocks on transparent huge pages (render/base/huge_pages.cpp).
// Checked from the kernel's side: /proc/self/smaps counts the huge pages backing the block's mapping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string thpMode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  std::getline(in, line);
  const auto open = line.find('['), close = line.find(']');
  return open == std::string::npos || close == std::string::npos ? "" : line.substr(open + 1, close - open - 1);
}

// AnonHugePages (kB) summed over the mappings that overlap [address, address + bytes), or -1 if none
// does. madvise splits a block's mapping at its first and last whole 2 MB page, so a block can span three.
long hugeKbIn(const void* address, std::size_t bytes) {
  std::ifstream smaps("/proc/self/smaps");
  const auto first = std::uintptr_t(address), last = first + bytes;
  std::string line;
  bool inside = false;
  long total = -1;
  while (std::getline(smaps, line)) {
    std::uintptr_t begin = 0, end = 0;
    char dash = 0;
    std::istringstream range(line);
    if (line.find('-') < line.find(' ') && range >> std::hex >> begin >> dash >> end && dash == '-') {
      inside = begin < last && first < end;
    } else if (inside && line.rfind("AnonHugePages:", 0) == 0) {
      total = std::max(total, 0L) + std::stol(line.substr(14));
    }
  }
  return total;
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

TEST(HugePages, BigBlocksFaultInTwoMegabytePages) {
  if (kSanitized) GTEST_SKIP() << "sanitizer builds keep their own allocator";
  const std::string mode = thpMode();
  if (mode != "madvise") GTEST_SKIP() << "transparent huge pages are '" << mode << "', not 'madvise'";
  const std::size_t bytes = std::size_t(32) << 20;
  std::vector<unsigned char> block(bytes, 1);  // written front to back, as a load writes its arrays
  const long kb = hugeKbIn(block.data(), bytes);
  ASSERT_GE(kb, 0) << "no mapping holds the block";
  // 32 MB holds at least 15 whole 2 MB pages; allow the kernel to refuse a few when memory is fragmented.
  EXPECT_GE(kb, 8 * 2048) << "the block is on 4 KB pages";
}

TEST(HugePages, SmallBlocksStayOnSmallPages) {
  if (kSanitized) GTEST_SKIP() << "sanitizer builds keep their own allocator";
  // A block under 2 MB gets no advice; the heap it comes from must not turn huge because of it.
  auto small = std::make_unique<unsigned char[]>(std::size_t(1) << 20);
  small[0] = 1;
  EXPECT_EQ(hugeKbIn(small.get(), std::size_t(1) << 20), 0);
}

}  // namespace

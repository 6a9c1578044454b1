// Big allocations on 2 MB pages. A model's arrays (the file's bytes, tinygltf's copy of its buffer, the
// scene's streams, the read-back image) are tens of megabytes written once, front to back. The kernel
// backs them one 4 KB page at a time, each on a page fault; on a virtual machine a fault can trap to the
// hypervisor (about 11 us each on the machine the README's figures come from), and a 1M-triangle load took
// 35,000 of them. Marked for transparent huge pages they fault once per 2 MB.
//
// glibc does the same for every malloc with GLIBC_TUNABLES=glibc.malloc.hugetlb=1, which a program cannot
// set for itself once running; so the executables replace the global operator new (a replacement C++
// allows for exactly this) with malloc plus madvise(MADV_HUGEPAGE) over the block's whole 2 MB pages.
// Blocks below 2 MB, and memory the GL driver allocates with malloc itself, are left as they were. Where
// huge pages are off (transparent_hugepage = never) madvise does nothing and this is plain malloc.
//
// Linked into the executables only (an object library: a static library's member is not pulled in to
// replace operator new), and left out of sanitizer builds, whose allocators replace it themselves.
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t(2) << 20;

void* allocate(std::size_t bytes) {
  void* p = std::malloc(bytes == 0 ? 1 : bytes);
  if (p == nullptr) throw std::bad_alloc();
  if (bytes >= kHugePage) {
    const std::uintptr_t begin = (std::uintptr_t(p) + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t end = (std::uintptr_t(p) + bytes) & ~(kHugePage - 1);
    // Advice only: on failure the block stays on 4 KB pages, which is what it would have had anyway.
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
  return p;
}

}  // namespace

void* operator new(std::size_t bytes) {
  return allocate(bytes);
}
void* operator new[](std::size_t bytes) {
  return allocate(bytes);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

#endif

// Welding: which vertices share exactly the same position, by open addressing over the positions'
// bit patterns.
#include <algorithm>
#include <cstring>

#include "normals.hpp"
#include "parallel.hpp"

namespace lightlab {
namespace {

thread_local normals_detail::Scratch t_weldScratch;

inline std::uint32_t canonicalBits(float f) {
  // +0 and -0 weld; every other value compares by its bit pattern.
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b == 0x80000000u ? 0u : b;
}

inline std::uint32_t hashPosition(const glm::vec3& p) {
  std::uint32_t h = canonicalBits(p.x) * 0x9E3779B1u;
  h ^= canonicalBits(p.y) * 0x85EBCA77u;
  h = (h << 13) | (h >> 19);
  h ^= canonicalBits(p.z) * 0xC2B2AE3Du;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  return h;
}

inline bool samePosition(const glm::vec3& a, const glm::vec3& b) {
  return canonicalBits(a.x) == canonicalBits(b.x) && canonicalBits(a.y) == canonicalBits(b.y) &&
         canonicalBits(a.z) == canonicalBits(b.z);
}

}  // namespace

std::vector<std::uint32_t> weldMap(const std::vector<glm::vec3>& positions) {
  const std::size_t n = positions.size();
  std::vector<std::uint32_t> map(n);
  if (n == 0) return map;
  std::size_t cap = 16;
  while (cap < 2 * n) cap *= 2;
  const std::size_t mask = cap - 1;
  // Slots hold (hash, index + 1) so most probes settle without touching the positions.
  struct Slot {
    std::uint32_t hash;
    std::uint32_t index1;
  };
  Slot* const table = static_cast<Slot*>(t_weldScratch.get(sizeof(Slot) * cap));
  std::memset(static_cast<void*>(table), 0, sizeof(Slot) * cap);
  // Hashes are computed a few vertices ahead so each slot's cache line is prefetched before use.
  constexpr std::size_t kAhead = 16;
  std::uint32_t ring[kAhead];
  for (std::size_t i = 0; i < std::min(n, kAhead); ++i) {
    ring[i] = hashPosition(positions[i]);
    __builtin_prefetch(&table[ring[i] & mask]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t h = ring[i % kAhead];
    if (i + kAhead < n) {
      const std::uint32_t ha = hashPosition(positions[i + kAhead]);
      ring[(i + kAhead) % kAhead] = ha;
      __builtin_prefetch(&table[ha & mask]);
    }
    std::size_t s = h & mask;
    for (;;) {
      Slot& slot = table[s];
      if (slot.index1 == 0) {
        slot = {h, static_cast<std::uint32_t>(i + 1)};
        map[i] = static_cast<std::uint32_t>(i);
        break;
      }
      if (slot.hash == h && samePosition(positions[slot.index1 - 1], positions[i])) {
        map[i] = slot.index1 - 1;
        break;
      }
      s = (s + 1) & mask;
    }
  }
  return map;
}

}  // namespace lightlab

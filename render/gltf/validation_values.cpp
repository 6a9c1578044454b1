// The checks of the values accessors hold (index ranges, finite floats): the bulk of a large model's
// validation, so they run as chunks on both threads. Chunks are numbered in the order a serial run meets
// their elements, and the lowest failing chunk's error is the one reported, so the message does not
// depend on the threads.
#include <atomic>
#include <cmath>
#include <cstring>

#include "gltf/common.hpp"
#include "gltf/two_threads.hpp"
#include "gltf/validation_steps.hpp"

namespace lightlab::gltf {
namespace {

// Elements per chunk: small enough that a cancel is seen within a fraction of a millisecond, large
// enough that claiming a chunk costs nothing beside it.
constexpr std::size_t kIndexChunk = std::size_t(1) << 18;
constexpr std::size_t kFloatChunk = std::size_t(1) << 16;

/// A range of one accessor's elements.
struct Chunk {
  std::size_t item = 0;  // the index check or the accessor
  std::size_t begin = 0, end = 0;
  bool whole = false;  // sparse: read and checked in one piece (substitution needs the whole list)
};

std::vector<Chunk> chunksOf(std::size_t item, std::size_t count, bool whole, std::size_t size) {
  if (whole) return {{item, 0, count, true}};
  std::vector<Chunk> out;
  for (std::size_t b = 0; b < count; b += size) out.push_back({item, b, std::min(count, b + size), false});
  return out;
}

void checkIndexRange(const Validation& v, const IndexCheck& c, const std::vector<std::uint32_t>& indices,
                     std::size_t begin, std::size_t end) {
  const int ct = v.model.accessors[c.accessor].componentType;
  const std::uint32_t restart = ct == kUnsignedByte ? 0xFFu : ct == kUnsignedShort ? 0xFFFFu : 0xFFFFFFFFu;
  for (std::size_t k = begin; k < end; ++k) {
    if (indices[k] == restart) {
      v.fail("indices " + c.where + " (accessor " + std::to_string(c.accessor) + ") element " +
             std::to_string(k) + " is the primitive restart value " + std::to_string(restart) +
             ", which glTF does not allow");
    }
    if (indices[k] >= c.vertexCount) {
      v.fail("indices " + c.where + " (accessor " + std::to_string(c.accessor) + ") element " +
             std::to_string(k) + " is " + std::to_string(indices[k]) + " but there are only " +
             std::to_string(c.vertexCount) + " vertices");
    }
  }
}

// Reads elements [begin, end) of an index accessor into `indices` (sized to its count) and checks them.
void checkIndexChunk(const Validation& v, const IndexCheck& c, std::vector<std::uint32_t>& indices,
                     const Chunk& chunk) {
  const AccessorView& view = v.out.accessors[c.accessor];
  if (chunk.whole) {
    indices = readIndexValues(view, v.context(v.out.accessorLabel(c.accessor)));
  } else if (view.data != nullptr) {  // without a bufferView the list is the zeros it was sized with
    const int ct = view.componentType;
    const auto cs = std::size_t(componentSize(ct));
    if (ct == kUnsignedInt) {  // index views have no byteStride
      std::memcpy(indices.data() + chunk.begin, view.data + chunk.begin * cs,
                  (chunk.end - chunk.begin) * sizeof(std::uint32_t));
    } else {
      for (std::size_t e = chunk.begin; e < chunk.end; ++e) indices[e] = readUint(view.data + e * cs, ct);
    }
  }
  checkIndexRange(v, c, indices, chunk.begin, chunk.end);
}

void checkFloatChunk(const Validation& v, const Chunk& chunk) {
  const std::size_t i = chunk.item;
  const AccessorView& view = v.out.accessors[i];
  const std::size_t nc = std::size_t(view.components);
  const auto reject = [&](std::size_t element, float value) {
    v.fail(v.out.accessorLabel(i) + " element " + std::to_string(element) + " contains " +
           formatNumber(value) + " (glTF floats must be finite)");
  };
  if (!chunk.whole) {  // scanned in place: no copy of what may be most of the file
    const std::size_t bytes = nc * sizeof(float);
    for (std::size_t e = chunk.begin; e < chunk.end; ++e) {
      float f[16];  // up to MAT4
      std::memcpy(f, view.data + e * view.stride, bytes);
      for (std::size_t c = 0; c < nc; ++c)
        if (!std::isfinite(f[c])) reject(e, f[c]);
    }
    return;
  }
  const std::vector<float> values = readFloats(view, v.context(v.out.accessorLabel(i)));
  for (std::size_t k = 0; k < values.size(); ++k)
    if (!std::isfinite(values[k])) reject(k / nc, values[k]);
}

std::vector<Chunk> floatChunks(const Validation& v, const FloatChecks& floats) {
  std::vector<Chunk> out;
  for (std::size_t i = 0; i < v.model.accessors.size(); ++i) {
    const AccessorView& view = v.out.accessors[i];
    if (view.componentType != kFloat || (!view.data && view.sparseCount == 0)) continue;
    if (floats.usedAsNormal[i] && !floats.usedOtherwise[i]) continue;
    for (const Chunk& c : chunksOf(i, view.count, view.sparseCount > 0, kFloatChunk)) out.push_back(c);
  }
  return out;
}

std::size_t elements(const std::vector<Chunk>& chunks) {
  std::size_t n = 0;
  for (const Chunk& c : chunks) n += c.end - c.begin;
  return n;
}

}  // namespace

// Two passes: the first sizes every index list (the page faults of a large one are the costliest part)
// beside the float scans; the second fills and checks the lists in chunks. Index chunks come before
// every float chunk in a serial run, so a failing index chunk wins over any float failure.
void checkValues(const Validation& v, const FloatChecks* floats, LoadContext& context) {
  const std::vector<IndexCheck>& checks = *v.indexChecks;
  std::vector<Chunk> indexChunks;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const AccessorView& view = v.out.accessors[checks[i].accessor];
    for (const Chunk& c : chunksOf(i, view.count, view.sparseCount > 0, kIndexChunk))
      indexChunks.push_back(c);
  }
  const std::vector<Chunk> floatWork = floats != nullptr ? floatChunks(v, *floats) : std::vector<Chunk>();
  const std::size_t total = 2 * elements(indexChunks) + elements(floatWork);
  const bool two = context.twoThreads(total);
  std::atomic<std::size_t> done{0};
  const auto progress = [&] {
    context.report(LoadStage::Validating, total ? double(done) / double(total) : 1.0);
  };

  std::vector<std::vector<std::uint32_t>> lists(checks.size());
  const TaskFailure floatFailure = runTasks(
      checks.size() + floatWork.size(),
      [&](std::size_t t) {
        context.poll();
        if (t < checks.size()) {
          const AccessorView& view = v.out.accessors[checks[t].accessor];
          if (view.sparseCount == 0) lists[t].resize(view.count);
          done += view.count;
        } else {
          checkFloatChunk(v, floatWork[t - checks.size()]);
          done += floatWork[t - checks.size()].end - floatWork[t - checks.size()].begin;
        }
      },
      two, progress);
  // Sizing fails only for memory, which has no order; a float failure waits for the index chunks.
  if (floatFailure && floatFailure.task < checks.size()) std::rethrow_exception(floatFailure.error);
  runTasksOrThrow(
      indexChunks.size(),
      [&](std::size_t t) {
        context.poll();
        const Chunk& c = indexChunks[t];
        checkIndexChunk(v, checks[c.item], lists[c.item], c);
        done += c.end - c.begin;
      },
      two, progress);
  if (floatFailure) std::rethrow_exception(floatFailure.error);
  // In order, as a serial run stores them: a list checked twice keeps its last check.
  for (std::size_t i = 0; i < checks.size(); ++i)
    v.out.checkedIndices[checks[i].accessor] = std::move(lists[i]);
}

}  // namespace lightlab::gltf

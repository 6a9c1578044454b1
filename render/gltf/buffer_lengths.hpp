#pragma once
// Internal to the render library: each buffer's declared byteLength against the data that holds it (a
// data URI, an external file, the GLB's BIN chunk), checked before tinygltf reads the buffers, so a
// buffer that declares more than it holds is an error naming the buffer and both lengths.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gltf/file_access.hpp"
#include "internal.hpp"

namespace lightlab::gltf {

/// Where a model's buffers' bytes are.
struct BufferSources {
  bool binary = false;                         ///< a GLB: buffer 0 without a uri is its BIN chunk
  std::optional<std::uint64_t> binChunkBytes;  ///< the GLB's BIN chunk length, if it has one
  const FileAccess* access = nullptr;          ///< the URI rule and the model's folder
};

/// The length of a GLB's BIN chunk (the chunk after the JSON one, when it is BIN). `bytes` passed glbJson.
std::optional<std::uint64_t> glbBinChunkBytes(const std::vector<unsigned char>& bytes);

/// Throws Error(path, reason) for a buffer its data does not hold: a data URI or an external file of
/// another length (tinygltf takes exactly byteLength from each), a BIN chunk shorter than byteLength, or
/// a GLB without one. Returns warnings: a BIN chunk longer than byteLength by more than the 3 padding
/// bytes the GLB format allows. References the URI rule refuses, and missing files, are the load's to
/// report. `root` passed checkRawFields: every byteLength is a non-negative integer no larger than a file
/// this loader reads (one past that is refused there, as no data can hold it).
std::vector<std::string> checkBufferLengths(const std::string& path, const nlohmann::json& root,
                                            const BufferSources& sources);

}  // namespace lightlab::gltf

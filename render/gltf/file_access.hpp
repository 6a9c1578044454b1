#pragma once
// Internal to the render library: reading the model file and the files its URIs name, under the URI
// rule (absolute or folder-leaving URIs refused unless allowed; links inside the folder followed).
#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include "internal.hpp"

namespace lightlab::gltf {

// tinygltf takes sizes as unsigned int; stay well below that and below what a desktop can hold.
constexpr std::uint64_t kMaxFileBytes = std::uint64_t(1) << 31;

/// Reads a whole file of at most kMaxFileBytes; on failure returns false with the reason in `why`.
bool readFileBytes(const std::string& path, std::vector<unsigned char>* out, std::string* why);

/// What tinygltf's file callbacks may reach. They cannot throw through tinygltf, so they record.
struct FileAccess {
  std::string baseDir;  // absolute folder of the model, no trailing slash unless it is "/"
  bool allowExternalUris = false;
  std::vector<std::string> refusedUris;  // the reasons, naming each URI
};

/// The access rule for the files referenced by the model at `modelPath`.
FileAccess fileAccessFor(const std::string& modelPath, bool allowExternalUris);

/// The file a URI (percent-decoded) names under `access`'s rule, or "" where the rule refuses it (the
/// load then reports the refusal).
std::string allowedUriPath(const FileAccess& access, const std::string& uri);

/// tinygltf's file callbacks bound to `access`, which must outlive the load.
tinygltf::FsCallbacks fileCallbacks(FileAccess& access);

}  // namespace lightlab::gltf

#include "gltf/file_access.hpp"

#include <filesystem>
#include <fstream>

#include "quote.hpp"

namespace lightlab::gltf {
namespace {

namespace fs = std::filesystem;

bool fsFileExists(const std::string& path, void*) {
  if (path.empty()) return false;
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string folderPrefix(const FileAccess& access) {
  return access.baseDir.back() == '/' ? access.baseDir : access.baseDir + "/";
}

// Absolute, or climbing out of the model's folder.
bool isExternal(const fs::path& uriPath) {
  if (uriPath.is_absolute()) return true;
  const fs::path normal = uriPath.lexically_normal();
  return !normal.empty() && *normal.begin() == "..";
}

// tinygltf hands us JoinPath(baseDir, uri) and then JoinPath(".", uri); we map each candidate to the
// one file we allow, or to "" (which fsFileExists rejects).
std::string fsExpandFilePath(const std::string& joined, void* user) {
  auto* access = static_cast<FileAccess*>(user);
  const std::string prefix = folderPrefix(*access);
  // The "." candidate would resolve against the working directory, which has nothing to do with the model.
  if (joined.compare(0, prefix.size(), prefix) != 0) return std::string();
  const std::string uri = joined.substr(prefix.size());
  if (uri.empty()) return std::string();
  const fs::path uriPath(uri);
  if (isExternal(uriPath) && !access->allowExternalUris) {
    if (access->refusedUris.empty()) {
      access->refusedUris.push_back(
          "URI " + quote(uri) + " " +
          (uriPath.is_absolute() ? "is an absolute path" : "leaves the model's folder") +
          "; external files are refused unless allowExternalUris is set");
    }
    return std::string();
  }
  return uriPath.is_absolute() ? uri : joined;
}

bool fsReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  std::string why;
  try {
    if (readFileBytes(path, out, &why)) return true;
  } catch (const std::exception& e) {
    why = e.what();
  }
  if (err) *err += why;
  return false;
}

bool fsWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the loader never writes files";
  return false;
}

}  // namespace

bool readFileBytes(const std::string& path, std::vector<unsigned char>* out, std::string* why) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    *why = "file not found";
    return false;
  }
  if (fs::is_directory(st)) {
    *why = "is a directory, not a file";
    return false;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) {
    *why = "cannot read the file size (" + ec.message() + ")";
    return false;
  }
  if (size > kMaxFileBytes) {
    *why = "file is too large (" + std::to_string(size) + " bytes; the limit is " +
           std::to_string(kMaxFileBytes) + ")";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *why = "cannot open the file for reading";
    return false;
  }
  out->resize(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(out->data()), std::streamsize(size))) {
    *why = "read error";
    return false;
  }
  return true;
}

std::string allowedUriPath(const FileAccess& access, const std::string& uri) {
  if (uri.empty()) return std::string();
  const fs::path uriPath(uri);
  if (isExternal(uriPath) && !access.allowExternalUris) return std::string();
  return uriPath.is_absolute() ? uri : folderPrefix(access) + uri;
}

FileAccess fileAccessFor(const std::string& modelPath, bool allowExternalUris) {
  FileAccess access;
  access.allowExternalUris = allowExternalUris;
  std::error_code ec;
  fs::path dir = fs::absolute(fs::path(modelPath), ec).parent_path();
  if (ec || dir.empty()) dir = fs::path(modelPath).parent_path();
  access.baseDir = dir.empty() ? "." : dir.lexically_normal().string();
  if (access.baseDir.size() > 1 && access.baseDir.back() == '/') access.baseDir.pop_back();
  return access;
}

tinygltf::FsCallbacks fileCallbacks(FileAccess& access) {
  return {fsFileExists, fsExpandFilePath, fsReadWholeFile, fsWriteWholeFile, &access};
}

}  // namespace lightlab::gltf

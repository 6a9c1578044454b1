#include "atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "error.hpp"

namespace lightlab {

namespace fs = std::filesystem;

namespace {

std::string errnoText(int err) {
  return std::strerror(err);
}

// The path rename() must replace: a symbolic link is followed so the link itself stays a link.
fs::path resolvedTarget(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_symlink(fs::symlink_status(p, ec))) {
    const fs::path resolved = fs::weakly_canonical(p, ec);
    if (!ec) return resolved;
  }
  return p;
}

// The permission bits a plain fopen(path, "w") would give: the umask applied to 0666.
mode_t defaultFileMode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

}  // namespace

void checkOutputPath(const std::string& path) {
  if (path.empty()) throw Error(path, "the output path is empty");
  struct stat st {};
  const fs::path target = resolvedTarget(path);
  if (::stat(target.c_str(), &st) != 0) {
    if (errno == ENOENT) {
      const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
      std::error_code ec;
      if (!fs::is_directory(dir, ec)) throw Error(path, "the folder " + dir.string() + " does not exist");
      return;
    }
    throw Error(path, "cannot write: " + errnoText(errno));
  }
  if (S_ISDIR(st.st_mode)) throw Error(path, "is a directory, not a file to write");
  if (!S_ISREG(st.st_mode)) throw Error(path, "is not a regular file (a device, FIFO or socket); refused");
}

AtomicFile::AtomicFile(const std::string& path) : m_shownPath(path) {
  checkOutputPath(path);
  const fs::path target = resolvedTarget(path);
  m_target = target.string();
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // A dot name in the same folder: the rename stays on one file system, and file browsers hide it.
  std::string pattern = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) throw Error(path, "cannot create a file beside it: " + errnoText(errno));
  m_temp = pattern;
  struct stat st {};
  // Replacing a file keeps its permissions; a new one gets what fopen would have given it.
  const mode_t mode = ::stat(m_target.c_str(), &st) == 0 ? (st.st_mode & 07777) : defaultFileMode();
  ::fchmod(fd, mode);
  m_file = ::fdopen(fd, "wb");
  if (!m_file) {
    const int err = errno;
    ::close(fd);
    ::unlink(m_temp.c_str());
    throw Error(path, "cannot open a file beside it: " + errnoText(err));
  }
}

AtomicFile::~AtomicFile() {
  if (m_file) std::fclose(m_file);
  if (!m_temp.empty()) ::unlink(m_temp.c_str());
}

void AtomicFile::commit() {
  std::FILE* f = m_file;
  m_file = nullptr;
  const bool writeFailed = std::ferror(f) != 0;
  const int writeErr = errno;
  if (std::fclose(f) != 0) throw Error(m_shownPath, "cannot write: " + errnoText(errno));
  if (writeFailed) throw Error(m_shownPath, "cannot write: " + errnoText(writeErr));
  if (::rename(m_temp.c_str(), m_target.c_str()) != 0)
    throw Error(m_shownPath, "cannot replace the file: " + errnoText(errno));
  m_temp.clear();
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile out(path);
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), out.file()) != bytes.size())
    throw Error(path, "cannot write: " + errnoText(errno));
  out.commit();
}

}  // namespace lightlab

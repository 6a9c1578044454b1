#pragma once
// Writing a file so that a reader, a crash or a full disk never leaves it empty, truncated or deleted.
#include <cstdio>
#include <string>
#include <string_view>

namespace lightlab {

/// Refuses an output path whose target exists and is not a regular file (a directory, a device, a
/// FIFO): checked before any work, so `-o /dev/full` neither renders nor touches the device.
/// A symbolic link is judged by what it points to. Throws Error(path, reason).
void checkOutputPath(const std::string& path);

/// One file written beside its target under a temporary name and renamed over it by commit(), so
/// readers see the old content or the new one, never a part of it. Destroyed without commit() (an
/// error, an exception), it removes only its temporary file: the target stays as it was.
/// Atomic against the process dying at any point; durability across a power cut is not sought
/// (no fsync: it would cost every screenshot a disk flush).
class AtomicFile {
 public:
  /// Creates the temporary file. Throws Error(path, reason).
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The open temporary file to write into.
  std::FILE* file() const { return m_file; }
  /// Closes the temporary file, checks that every write reached it and renames it over the target.
  /// Throws Error(path, reason) and then leaves the target untouched.
  void commit();

 private:
  std::string m_target;  ///< the path renamed over (a symbolic link's final target)
  std::string m_shownPath;
  std::string m_temp;
  std::FILE* m_file = nullptr;
};

/// Writes bytes to path through an AtomicFile. Throws Error(path, reason).
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace lightlab

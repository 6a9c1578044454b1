#pragma once
// Keeping the user's work across a crash: the light setup is saved after every finished edit, and the
// next start offers it back when the previous editor did not exit normally.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace lightlab {

/// One editor session's claim on the recovery folder. While it lives, `running-PID` marks the session
/// as open; autosave() replaces `autosave-PID.json` atomically. A normal exit (the destructor) removes
/// both. A session that died leaves them behind, and the next SessionRecovery finds them.
class SessionRecovery {
 public:
  /// Claims the folder for this process and looks for sessions that ended abnormally.
  explicit SessionRecovery(std::filesystem::path dir);
  ~SessionRecovery();
  SessionRecovery(const SessionRecovery&) = delete;
  SessionRecovery& operator=(const SessionRecovery&) = delete;

  /// The newest setup a crashed session autosaved, if any (its JSON text).
  const std::optional<std::string>& recoverable() const { return m_recoverable; }
  /// Where that setup was found, for the message shown to the user.
  const std::filesystem::path& recoverablePath() const { return m_recoverablePath; }
  /// Forgets the crashed sessions' files (after a restore, or when the user declines it).
  void discardRecoverable();

  /// Saves the current setup, replacing the previous autosave whole. Throws Error on I/O failure.
  void autosave(const std::string& json);

 private:
  std::filesystem::path m_dir, m_marker, m_autosave;
  std::optional<std::string> m_recoverable;
  std::filesystem::path m_recoverablePath;
  std::vector<std::filesystem::path> m_stale;  ///< crashed sessions' markers and autosaves
};

/// Whether a process with this id is alive (a marker whose process is gone belongs to a crash).
bool processAlive(long pid);

}  // namespace lightlab

#include "session_recovery.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include "atomic_file.hpp"

namespace lightlab {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarkerPrefix = "running-";
constexpr const char* kAutosavePrefix = "autosave-";

std::optional<long> pidAfter(const std::string& name, const std::string& prefix, const std::string& suffix) {
  if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
    return std::nullopt;
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stol(digits);
}

std::optional<std::string> readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

bool processAlive(long pid) {
  if (pid <= 0) return false;
  return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

SessionRecovery::SessionRecovery(fs::path dir) : m_dir(std::move(dir)) {
  const long self = long(::getpid());
  std::error_code ec;
  fs::create_directories(m_dir, ec);
  m_marker = m_dir / (kMarkerPrefix + std::to_string(self));
  m_autosave = m_dir / (kAutosavePrefix + std::to_string(self) + ".json");

  // A marker whose process is gone is a session that never reached its normal exit.
  fs::file_time_type newest{};
  for (const fs::directory_entry& e : fs::directory_iterator(m_dir, ec)) {
    const std::string name = e.path().filename().string();
    const std::optional<long> pid = pidAfter(name, kMarkerPrefix, "");
    if (!pid || *pid == self || processAlive(*pid)) continue;
    m_stale.push_back(e.path());
    const fs::path saved = m_dir / (kAutosavePrefix + std::to_string(*pid) + ".json");
    if (!fs::exists(saved, ec)) continue;
    m_stale.push_back(saved);
    const fs::file_time_type when = fs::last_write_time(saved, ec);
    if (m_recoverable && when <= newest) continue;
    if (std::optional<std::string> text = readText(saved)) {
      m_recoverable = std::move(text);
      m_recoverablePath = saved;
      newest = when;
    }
  }
  writeFileAtomically(m_marker.string(), std::to_string(self) + "\n");
}

SessionRecovery::~SessionRecovery() {
  std::error_code ec;
  fs::remove(m_autosave, ec);
  fs::remove(m_marker, ec);
}

void SessionRecovery::discardRecoverable() {
  std::error_code ec;
  for (const fs::path& p : m_stale) fs::remove(p, ec);
  m_stale.clear();
  m_recoverable.reset();
  m_recoverablePath.clear();
}

void SessionRecovery::autosave(const std::string& json) {
  writeFileAtomically(m_autosave.string(), json);
}

}  // namespace lightlab

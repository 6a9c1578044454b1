#pragma once
// The editor's file conventions: screenshot names, the recent-files list, the per-user config folder.
// (Model names and sizes, shared with lightlab-render, are in render/scene/scene_source.hpp.)
#include <filesystem>
#include <string>
#include <vector>

#include "scene_source.hpp"  // modelStem and parseSize, which the editor uses with these

namespace lightlab {

/// "<stem>_NNN.png" numbered one past the highest such name in `existing` (001 when there is none).
std::string nextScreenshotName(const std::string& stem, const std::vector<std::string>& existing);

/// nextScreenshotName over the files in `folder` (missing folder: as if empty).
std::filesystem::path nextScreenshotPath(const std::filesystem::path& folder, const std::string& stem);

/// Most recently used first, no duplicates, at most `limit` entries.
class RecentFiles {
 public:
  explicit RecentFiles(std::size_t limit = 10) : m_limit(limit) {}
  void add(const std::string& path);
  void remove(const std::string& path);
  const std::vector<std::string>& items() const { return m_items; }
  /// A JSON array of paths (so a name may hold a newline), or the older plain list of one path per
  /// line; a missing or unreadable file gives an empty list.
  void load(const std::filesystem::path& file);
  /// As a JSON array, replaced atomically. Returns false if it cannot be written (the editor carries on).
  bool save(const std::filesystem::path& file) const;

 private:
  std::vector<std::string> m_items;
  std::size_t m_limit;
};

/// $XDG_CONFIG_HOME/lightlab, else $HOME/.config/lightlab, else ./.lightlab; created if missing.
std::filesystem::path editorConfigDir();

}  // namespace lightlab

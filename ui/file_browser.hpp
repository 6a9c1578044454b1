#pragma once
// The file browser the path dialogs embed (ImGui, no GL): the folder's entries under a filter, parent,
// home and recent files, the full path in a field that can still be typed into. The listing itself is
// file_listing.hpp's.
#include <filesystem>
#include <string>
#include <vector>

#include "file_listing.hpp"

namespace lightlab {

/// What a browser picks and how it treats the name in its field.
struct BrowseOptions {
  FileFilter filter;        ///< the files listed (folders always are)
  bool saving = false;      ///< the field names a file to write: moving between folders keeps its name
  bool pickFolder = false;  ///< a folder is the answer (the screenshot folder)
  bool builtins = false;    ///< recent "builtin:NAME" entries are listed too (models)
};

/// A folder view over one path field. draw() goes inside an open ImGui window.
class FileBrowser {
 public:
  /// Starts at `path` (a file or a folder; relative to the working folder; "builtin:..." kept as typed).
  void reset(const std::string& path, BrowseOptions options);
  /// Draws the browser filling the window's width and `height` pixels (the listing scrolls).
  /// True the frame the user confirms: Enter in the field on a file, or a double-click on a file.
  bool draw(const std::vector<std::string>* recent, float height, bool focusField);
  /// The full path in the field (what a confirm applies).
  const std::string& path() const { return m_path; }
  const std::filesystem::path& folder() const { return m_listing.folder; }
  /// Lists `folder` and shows it; the field keeps its name when saving.
  void go(const std::filesystem::path& folder);

 private:
  void topRow(const std::vector<std::string>* recent);
  bool entries(float height);
  void choose(const std::string& path);
  /// Lists the folder again (the field is left alone).
  void relist() { relist(m_listing.folder); }
  void relist(const std::filesystem::path& folder);

  BrowseOptions m_options;
  FolderListing m_listing;
  std::string m_path;
  std::string m_selected;   ///< the entry name last clicked
  bool m_allFiles = false;  ///< the filter switched off
};

}  // namespace lightlab

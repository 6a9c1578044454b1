#pragma once
// The file browser's logic, without ImGui: a folder's entries (folders first, sorted, hidden files
// hidden), the filter by extension, parent and home folders, and what a typed path names.
#include <filesystem>
#include <string>
#include <vector>

namespace lightlab {

/// One entry of a folder as the browser lists it.
struct FolderEntry {
  std::string name;  ///< the file name, no folder
  bool folder = false;
};

/// What a dialog lists: its label ("glTF (.gltf, .glb)") and the extensions it keeps (".gltf", lower
/// case; empty = every file). Folders are always listed.
struct FileFilter {
  std::string label;
  std::vector<std::string> extensions;
};

/// Whether `name` ends in one of the filter's extensions (case-insensitive); an empty filter keeps all.
bool matchesFilter(const std::string& name, const FileFilter& filter);

/// Folders first, then files; each group by name ignoring case, ties broken by the exact bytes.
bool entryBefore(const FolderEntry& a, const FolderEntry& b);

/// A folder's listing, or why it could not be read (the entries then are empty).
struct FolderListing {
  std::filesystem::path folder;  ///< absolute, lexically normal
  std::vector<FolderEntry> entries;
  std::string error;  ///< empty on success
};

/// Lists `folder`: sorted by entryBefore, hidden (dot) entries left out unless `showHidden`, files
/// kept only when they match `filter`. A link counts as what it points to; a broken one as a file.
FolderListing listFolder(const std::filesystem::path& folder, const FileFilter& filter,
                         bool showHidden = false);

/// `path` made absolute (against the working folder) and lexically normal, without a trailing slash.
std::filesystem::path absoluteFolder(const std::filesystem::path& path);
/// The folder above `folder` (the root stays the root).
std::filesystem::path parentFolder(const std::filesystem::path& folder);
/// $HOME, else the working folder.
std::filesystem::path homeFolder();

/// What a path typed into the browser's field is, read relative to `folder` when it is not absolute.
struct TypedPath {
  std::filesystem::path path;  ///< absolute
  bool isFolder = false;       ///< an existing folder: the browser goes there rather than confirming
};
TypedPath resolveTypedPath(const std::string& typed, const std::filesystem::path& folder);

}  // namespace lightlab

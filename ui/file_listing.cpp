#include "file_listing.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <system_error>

namespace lightlab {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace

bool matchesFilter(const std::string& name, const FileFilter& filter) {
  if (filter.extensions.empty()) return true;
  const std::string n = lower(name);
  for (const std::string& ext : filter.extensions) {
    const std::string e = lower(ext);
    // ".glb" alone is a hidden file's name, not a file of that type.
    if (n.size() > e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0) return true;
  }
  return false;
}

bool entryBefore(const FolderEntry& a, const FolderEntry& b) {
  if (a.folder != b.folder) return a.folder;
  const std::string la = lower(a.name), lb = lower(b.name);
  if (la != lb) return la < lb;
  return a.name < b.name;
}

FolderListing listFolder(const fs::path& folder, const FileFilter& filter, bool showHidden) {
  FolderListing out;
  out.folder = absoluteFolder(folder);
  std::error_code ec;
  fs::directory_iterator it(out.folder, ec), end;
  if (ec) {
    out.error = "cannot read " + out.folder.string() + ": " + ec.message();
    return out;
  }
  for (; it != end; it.increment(ec)) {
    if (ec) break;
    FolderEntry e;
    e.name = it->path().filename().string();
    if (!showHidden && !e.name.empty() && e.name[0] == '.') continue;
    std::error_code typeError;
    e.folder = it->is_directory(typeError);  // follows links; a broken one is not a folder
    if (!e.folder && !matchesFilter(e.name, filter)) continue;
    out.entries.push_back(std::move(e));
  }
  if (ec) out.error = "reading " + out.folder.string() + " stopped: " + ec.message();
  std::sort(out.entries.begin(), out.entries.end(), entryBefore);
  return out;
}

fs::path absoluteFolder(const fs::path& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path.empty() ? fs::path(".") : path, ec);
  if (ec) p = path;
  p = p.lexically_normal();
  // "/a/b/" normalizes to "/a/b/": drop the empty last part so parent and display agree.
  if (p.has_relative_path() && !p.has_filename()) p = p.parent_path();
  return p;
}

fs::path parentFolder(const fs::path& folder) {
  const fs::path p = absoluteFolder(folder);
  return p.has_relative_path() ? p.parent_path() : p;
}

fs::path homeFolder() {
  const char* home = std::getenv("HOME");
  return absoluteFolder(home && *home ? fs::path(home) : fs::path("."));
}

TypedPath resolveTypedPath(const std::string& typed, const fs::path& folder) {
  TypedPath t;
  fs::path p(typed);
  if (!typed.empty() && typed[0] == '~' && (typed.size() == 1 || typed[1] == '/'))
    p = homeFolder() / typed.substr(std::min<std::size_t>(2, typed.size()));
  if (p.is_relative()) p = absoluteFolder(folder) / p;
  t.path = absoluteFolder(p);
  std::error_code ec;
  t.isFolder = fs::is_directory(t.path, ec);
  return t;
}

}  // namespace lightlab

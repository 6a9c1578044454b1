#include "editor_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "atomic_file.hpp"

namespace lightlab {

namespace fs = std::filesystem;

std::string nextScreenshotName(const std::string& stem, const std::vector<std::string>& existing) {
  const std::string prefix = stem + "_";
  const std::string suffix = ".png";
  long highest = 0;
  for (const std::string& name : existing) {
    if (name.size() <= prefix.size() + suffix.size()) continue;
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.empty() || digits.size() > 9) continue;
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) continue;
    highest = std::max(highest, std::stol(digits));
  }
  std::string number = std::to_string(highest + 1);
  if (number.size() < 3) number.insert(0, 3 - number.size(), '0');
  return prefix + number + suffix;
}

fs::path nextScreenshotPath(const fs::path& folder, const std::string& stem) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(folder.empty() ? fs::path(".") : folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    names.push_back(it->path().filename().string());
  }
  return folder / nextScreenshotName(stem, names);
}

void RecentFiles::add(const std::string& path) {
  if (path.empty()) return;
  remove(path);
  m_items.insert(m_items.begin(), path);
  if (m_items.size() > m_limit) m_items.resize(m_limit);
}

void RecentFiles::remove(const std::string& path) {
  m_items.erase(std::remove(m_items.begin(), m_items.end(), path), m_items.end());
}

void RecentFiles::load(const fs::path& file) {
  m_items.clear();
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string content = text.str();
  std::vector<std::string> paths;
  const std::size_t first = content.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && content[first] == '[') {
    // A JSON array of strings; anything else in it (or a damaged file) is skipped, not fatal.
    const nlohmann::json list = nlohmann::json::parse(content, nullptr, false);
    if (list.is_array())
      for (const nlohmann::json& item : list)
        if (item.is_string() && !item.get<std::string>().empty()) paths.push_back(item.get<std::string>());
  } else {
    // The plain list of older versions: one path per line.
    std::istringstream lines(content);
    std::string line;
    while (std::getline(lines, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (!line.empty()) paths.push_back(line);
    }
  }
  // Re-adding oldest first keeps the order and drops duplicates.
  for (auto it = paths.rbegin(); it != paths.rend(); ++it) add(*it);
}

bool RecentFiles::save(const fs::path& file) const {
  try {
    writeFileAtomically(file.string(), nlohmann::json(m_items).dump(1) + "\n");
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

fs::path editorConfigDir() {
  fs::path dir;
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  if (xdg && *xdg) {
    dir = fs::path(xdg) / "lightlab";
  } else if (home && *home) {
    dir = fs::path(home) / ".config" / "lightlab";
  } else {
    dir = fs::path(".lightlab");
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  return dir;
}

}  // namespace lightlab

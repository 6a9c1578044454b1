#include "scene_source.hpp"

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>

#include "builtin_models.hpp"
#include "error.hpp"
#include "gltf_loader.hpp"
#include "quote.hpp"

namespace lightlab {
namespace {

const std::string kBuiltin = "builtin:";

// A built-in is made in one step (a 1M-triangle sphere in about 40 ms), so it reports its start and end
// and is cancelled before or after it. It is held to the load budget as a file is: from the size asked
// for before anything is made, then exactly (its grid rounds the count a little either way).
Scene loadBuiltin(const std::string& source, const LoadOptions& options) {
  const auto poll = [&] {
    if (options.cancel != nullptr && options.cancel->load()) throw LoadCancelled(source, "load cancelled");
  };
  if (options.onProgress) options.onProgress(0.0f, "converting");
  poll();
  const std::string spec = source.substr(kBuiltin.size());
  checkLoadBudget(source, builtinRequest(spec), options.budget);
  Scene scene = makeBuiltin(spec);
  checkLoadBudget(source, sceneCost(scene), options.budget);
  if (options.onProgress) options.onProgress(1.0f, "converting");
  poll();
  return scene;
}

}  // namespace

Scene loadScene(const std::string& source, const LoadOptions& options) {
  if (source.compare(0, kBuiltin.size(), kBuiltin) == 0) {
    try {
      return loadBuiltin(source, options);
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      throw Error(source, oneLine(e.what()));
    }
  }
  return loadGltf(source, options);
}

std::string modelStem(const std::string& source) {
  std::string name;
  if (source.compare(0, kBuiltin.size(), kBuiltin) == 0) {
    name = source.substr(kBuiltin.size());
    name = name.substr(0, name.find(':'));
  } else {
    name = std::filesystem::path(source).stem().string();
  }
  std::string out;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    out += (std::isalnum(u) || c == '-' || c == '_' || c == '.') ? c : '_';
  }
  return out.empty() ? std::string("scene") : out;
}

bool parseSize(const std::string& text, int maxSize, int& width, int& height) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) return false;
  const std::string a = text.substr(0, x), b = text.substr(x + 1);
  auto digits = [](const std::string& s) {
    return s.size() <= 6 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!digits(a) || !digits(b)) return false;
  const int w = std::stoi(a), h = std::stoi(b);
  if (w < 1 || h < 1 || w > maxSize || h > maxSize) return false;
  width = w;
  height = h;
  return true;
}

}  // namespace lightlab

#include "settings.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <unordered_set>
#include <utility>
#include <variant>
#include <vector>

#include "error.hpp"
#include "json_bounds.hpp"
#include "png_io.hpp"
#include "quote.hpp"
#include "settings_schema.hpp"
#include "unit_vector.hpp"

namespace lightlab {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;  // written in a reading order: version, light, ...

constexpr int kSettingsVersion = 1;
constexpr std::uintmax_t kMaxSettingsFileBytes = 16u << 20;
// A settings document nests three levels (light.direction's array); past this it is not one, and
// nlohmann's parser with the duplicate-key callback spends memory on every level.
constexpr int kMaxSettingsJsonDepth = 32;

// The float's shortest round-trip digits as a double, so 0.1f is written "0.1", not
// "0.10000000149011612", and reads back as the same float.
Json number(float f) {
  if (!std::isfinite(f)) return nullptr;
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, f).ptr;
  double d = 0.0;
  std::from_chars(buf, end, d);
  return d;
}

template <int N>
Json vec(const glm::vec<N, float>& v) {
  Json a = Json::array();
  for (int i = 0; i < N; ++i) a.push_back(number(v[i]));
  return a;
}

// The value of one schema field as the writer puts it.
Json fieldJson(const SettingField& field, const Settings& settings) {
  Settings& s = const_cast<Settings&>(settings);  // the accessors only read here
  return std::visit(
      [&s](const auto& ref) -> Json {
        using R = std::decay_t<decltype(ref)>;
        if constexpr (std::is_same_v<R, EnumRef>)
          return ref.name(s);
        else if constexpr (std::is_same_v<R, FieldRef<float>>)
          return number(ref(s));
        else if constexpr (std::is_same_v<R, FieldRef<glm::vec3>> || std::is_same_v<R, FieldRef<glm::vec4>>)
          return vec(ref(s));
        else
          return ref(s);
      },
      field.value);
}

// The schema's rows nested by their dotted paths; ordered_json keeps the rows' order.
OrderedJson toJson(const Settings& s) {
  OrderedJson j = OrderedJson::object();
  j["version"] = kSettingsVersion;
  const Settings defaults;
  for (const SettingField& field : settingsSchema()) {
    if (!field.writtenWhenDefault && fieldText(field, s) == fieldText(field, defaults)) continue;
    OrderedJson* node = &j;
    std::size_t start = 0;
    for (std::size_t dot; (dot = field.path.find('.', start)) != std::string::npos; start = dot + 1)
      node = &(*node)[field.path.substr(start, dot - start)];
    (*node)[field.path.substr(start)] = fieldJson(field, s);
  }
  return j;
}

// Puts arrays that hold no arrays or objects on one line: "direction": [1.0, 0.0, 0.0] reads and
// edits better than one number per line. Safe because no string in the output holds a bracket.
std::string inlineFlatArrays(const std::string& pretty) {
  std::string out;
  out.reserve(pretty.size());
  for (std::size_t i = 0; i < pretty.size(); ++i) {
    if (pretty[i] != '[') {
      out += pretty[i];
      continue;
    }
    const std::size_t close = pretty.find_first_of("[]{", i + 1);
    if (close == std::string::npos || pretty[close] != ']') {
      out += pretty[i];
      continue;
    }
    out += '[';
    bool space = false;
    for (std::size_t k = i + 1; k < close; ++k) {
      const char c = pretty[k];
      if (c == '\n' || c == ' ') {
        space = true;
        continue;
      }
      if (space && out.back() == ',') out += ' ';
      space = false;
      out += c;
    }
    out += ']';
    i = close;
  }
  return out;
}

// A key from the file as a message shows it: plain names as they are, anything else quoted (a
// newline or an escape sequence in a key must not reach the terminal raw).
std::string keyText(const std::string& key) {
  const bool plain = !key.empty() && key.size() <= 64 && std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  return plain ? key : quote(key);
}

// Parses JSON, refusing a key given twice in one object: nlohmann keeps the last silently, so a file
// with two "ambientIntensity" would render with one of them and no hint why.
Json parseRefusingDuplicates(const std::string& text, const std::string& source) {
  struct Level {
    std::unordered_set<std::string> keys;  // a 16 MiB file may hold a million keys
    std::string path;
    std::string lastKey;
    bool array = false;
  };
  std::vector<Level> levels;
  auto childPath = [&levels]() {
    if (levels.empty()) return std::string();
    const Level& up = levels.back();
    if (up.array) return up.path + "[]";
    return up.path.empty() ? up.lastKey : up.path + "." + up.lastKey;
  };
  const Json::parser_callback_t onEvent = [&](int, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        levels.push_back({{}, childPath(), {}, event == Json::parse_event_t::array_start});
        break;
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (!levels.empty()) levels.pop_back();
        break;
      case Json::parse_event_t::key: {
        Level& level = levels.back();
        const std::string key = parsed.get<std::string>(), shown = keyText(key);
        if (!level.keys.insert(key).second)
          throw Error(source, (level.path.empty() ? shown : level.path + "." + shown) + ": duplicate key");
        level.lastKey = shown;
        break;
      }
      default:
        break;
    }
    return true;
  };
  return Json::parse(text, onEvent);
}

// Reads JSON over a Settings; every failure names the field by its dotted path.
class Reader {
 public:
  explicit Reader(const std::string& source) : m_source(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw Error(m_source, path + ": " + reason);
  }

  // The object at `path` ("" for the top): its keys are the next components of the schema's paths
  // under it. Unknown keys are errors: a misspelt "ambientIntensty" silently keeping the default would
  // be a wrong picture with no hint why.
  void object(const Json& j, const std::string& path, Settings& s) const {
    if (!j.is_object()) fail(path, "expected an object");
    const std::string prefix = path.empty() ? "" : path + ".";
    std::vector<std::string> keys;
    if (path.empty()) keys.push_back("version");
    for (const SettingField& f : settingsSchema()) {
      if (f.path.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string key = f.path.substr(prefix.size(), f.path.find('.', prefix.size()) - prefix.size());
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) keys.push_back(key);
    }
    for (const auto& [key, value] : j.items()) {
      const std::string sub = prefix + key;
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        std::string list;
        for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
        fail(prefix + keyText(key), "unknown key (expected one of " + list + ")");
      }
      if (sub == "version") {
        version(value, sub);
        continue;
      }
      const auto& schema = settingsSchema();
      const auto leaf =
          std::find_if(schema.begin(), schema.end(), [&sub](const SettingField& f) { return f.path == sub; });
      if (leaf != schema.end())
        field(*leaf, value, sub, s);
      else
        object(value, sub, s);
    }
  }

 private:
  void version(const Json& j, const std::string& path) const {
    const int v = readInt(j, path);
    if (v != kSettingsVersion)
      fail(path, "unsupported version " + std::to_string(v) + " (this LightLab reads " +
                     std::to_string(kSettingsVersion) + ")");
  }

  void field(const SettingField& f, const Json& j, const std::string& path, Settings& s) const {
    std::visit(
        [&](const auto& ref) {
          using R = std::decay_t<decltype(ref)>;
          if constexpr (std::is_same_v<R, FieldRef<bool>>)
            ref(s) = readBool(j, path);
          else if constexpr (std::is_same_v<R, FieldRef<int>>)
            ref(s) = readInt(j, path);
          else if constexpr (std::is_same_v<R, FieldRef<float>>)
            ref(s) = readFloat(j, path);
          else if constexpr (std::is_same_v<R, FieldRef<glm::vec3>>)
            ref(s) = readVec<3>(j, path);
          else if constexpr (std::is_same_v<R, FieldRef<glm::vec4>>)
            ref(s) = readVec<4>(j, path);
          else
            readEnum(ref, j, path, s);
        },
        f.value);
  }

  float readFloat(const Json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number");
    const double d = j.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max()))
      fail(path, "number out of range");
    return float(d);
  }

  int readInt(const Json& j, const std::string& path) const {
    if (!j.is_number_integer()) fail(path, "expected an integer");
    if (j.is_number_unsigned()) {
      const auto u = j.get<std::uint64_t>();
      if (u > std::uint64_t(std::numeric_limits<int>::max())) fail(path, "integer out of range");
      return int(u);
    }
    const auto i = j.get<std::int64_t>();
    if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max())
      fail(path, "integer out of range");
    return int(i);
  }

  bool readBool(const Json& j, const std::string& path) const {
    if (!j.is_boolean()) fail(path, "expected true or false");
    return j.get<bool>();
  }

  template <int N>
  glm::vec<N, float> readVec(const Json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != N) fail(path, "expected " + std::to_string(N) + " numbers");
    glm::vec<N, float> v;
    for (int i = 0; i < N; ++i) {
      if (!j[std::size_t(i)].is_number()) fail(path, "expected " + std::to_string(N) + " numbers");
      v[i] = readFloat(j[std::size_t(i)], path + "[" + std::to_string(i) + "]");
    }
    return v;
  }

  void readEnum(const EnumRef& e, const Json& j, const std::string& path, Settings& s) const {
    std::string list;
    for (const std::string& n : e.names) list += (list.empty() ? "" : ", ") + n;
    if (!j.is_string()) fail(path, "expected a string (one of " + list + ")");
    if (!e.set(s, j.get<std::string>()))
      fail(path, "unknown value " + quote(j.get<std::string>()) + " (expected one of " + list + ")");
  }

  const std::string& m_source;
};

template <int N>
bool finite(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

template <int N>
bool nonNegative(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (!(v[i] >= 0.0f)) return false;
  return true;
}

// Any finite non-zero vector: it is normalised scale-safely (1e-30 and 3e38 components alike).
bool usableDirection(const glm::vec3& v) {
  glm::vec3 unit;
  return scaleSafeNormalize(v, unit);
}

std::string str(double v) {
  return shortestText(float(v));
}

// Why `v` fails `f`'s check, or "" if it passes.
template <typename T>
std::string scalarProblem(const SettingField& f, T v, const Settings& s) {
  const std::string unit = *f.unit ? std::string(" ") + f.unit : "";
  const std::string got = std::is_same_v<T, int> ? std::to_string(int(v)) : str(double(v));
  switch (f.check) {
    case Check::Between:
      if (v >= f.min && v <= f.max) return "";
      if (std::is_same_v<T, int>)
        return f.path + " must be " + std::to_string(int(f.min)) + "-" + std::to_string(int(f.max)) +
               " (got " + got + ")";
      return f.path + " must be between " + str(f.min) + " and " + str(f.max) + unit + " (got " + got + ")";
    case Check::Open:
      if (v > f.min && v < f.max) return "";
      return f.path + " must be between " + str(f.min) + " and " + str(f.max) + unit + " (got " + got + ")";
    case Check::Positive:
      if (std::isfinite(double(v)) && v > 0) return "";
      return f.path + " must be a positive finite number (got " + got + ")";
    case Check::OneOf: {
      if (std::find(f.allowed.begin(), f.allowed.end(), int(v)) != f.allowed.end()) return "";
      std::string list;
      for (std::size_t i = 0; i < f.allowed.size(); ++i)
        list += (i == 0 ? "" : i + 1 == f.allowed.size() ? " or " : ", ") + std::to_string(f.allowed[i]);
      return f.path + " must be " + list + " (got " + got + ")";
    }
    case Check::Side:
      if (v >= f.min && v <= f.max) return "";
      return "output size must be 1.." + std::to_string(int(f.max)) + " per side (got " +
             std::to_string(s.output.width) + "x" + std::to_string(s.output.height) + ")";
    default:
      return "";
  }
}

template <int N>
std::string vectorProblem(const SettingField& f, const glm::vec<N, float>& v) {
  switch (f.check) {
    case Check::Colour:
      return finite(v) && nonNegative(v) ? "" : f.path + " must be finite and not negative";
    case Check::ColourAlpha:
      return finite(v) && nonNegative(v) && v[N - 1] <= 1.0f
                 ? ""
                 : f.path + " must be finite, not negative, with alpha at most 1";
    case Check::Finite:
      return finite(v) ? "" : f.path + " must be finite";
    case Check::Direction: {
      if constexpr (N == 3)
        if (usableDirection(v)) return "";
      std::string name = f.path;
      std::replace(name.begin(), name.end(), '.', ' ');
      return name + " must be a non-zero finite vector";
    }
    default:
      return "";
  }
}

std::string fieldProblem(const SettingField& f, const Settings& settings) {
  Settings& s = const_cast<Settings&>(settings);  // the accessors only read here
  return std::visit(
      [&](const auto& ref) -> std::string {
        using R = std::decay_t<decltype(ref)>;
        if constexpr (std::is_same_v<R, FieldRef<int>> || std::is_same_v<R, FieldRef<float>>)
          return scalarProblem(f, ref(s), settings);
        else if constexpr (std::is_same_v<R, FieldRef<glm::vec3>> || std::is_same_v<R, FieldRef<glm::vec4>>)
          return vectorProblem(f, ref(s));
        else
          return "";  // bools and enum names have nothing to check
      },
      f.value);
}

}  // namespace

std::string settingsToJson(const Settings& settings) {
  // ASCII only, so the text fits a PNG tEXt chunk (Latin-1) unchanged.
  return inlineFlatArrays(toJson(settings).dump(2, ' ', true)) + "\n";
}

Settings settingsFromJson(const std::string& json, const std::string& source, const Settings& base) {
  // The one gate for a file's text, a PNG's settings chunk and the editor's saved setups.
  checkJsonBounds(source, json, kMaxSettingsJsonDepth, kMaxSettingsFileBytes);
  Json j;
  try {
    j = parseRefusingDuplicates(json, source);
  } catch (const Json::exception& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix; keep its line and column.
    std::string what = e.what();
    const auto close = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) what.erase(0, close + 2);
    throw Error(source, "invalid JSON: " + what);
  }
  if (!j.is_object()) throw Error(source, "expected a JSON object");
  Settings s = base;
  Reader(source).object(j, "", s);
  validateSettings(s, source);
  return s;
}

void validateSettings(const Settings& s, const std::string& source) {
  auto fail = [&source](const std::string& reason) { throw Error(source, reason); };
  for (const SettingField& f : settingsSchema()) {
    const std::string problem = fieldProblem(f, s);
    if (!problem.empty()) fail(problem);
  }
  // What no single field can say: a manual camera's geometry.
  const CameraSettings& c = s.camera;
  if (!c.automatic) {
    // In double: eye and target far apart (1e20, or +-3e38) differ by more than a float holds.
    glm::dvec3 forward, up;
    if (!scaleSafeNormalize(glm::dvec3(c.target) - glm::dvec3(c.eye), forward))
      fail("camera.eye and camera.target must differ");
    if (!scaleSafeNormalize(glm::dvec3(c.up), up)) fail("camera.up must be a non-zero vector");
    if (glm::length(glm::cross(forward, up)) < 1e-4)
      fail("camera.up must not be parallel to the view direction");
  }
}

Settings loadSettingsFile(const std::string& path, const Settings& base) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw Error(path, "file not found");
  if (!std::filesystem::is_regular_file(status)) throw Error(path, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  char sig[8] = {};
  in.read(sig, sizeof sig);
  static constexpr unsigned char kPngSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (in.gcount() == 8 && std::memcmp(sig, kPngSig, 8) == 0) {
    // No size limit here: readPngSettings keeps at most one row of pixels, and LightLab's renders
    // are often larger than any settings file.
    in.close();
    const std::string json = readPngSettings(path);
    if (json.empty()) throw Error(path, "no LightLab settings in this PNG");
    return settingsFromJson(json, path, base);
  }
  in.clear();
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(path, "cannot read the file");
  if (std::uintmax_t(size) > kMaxSettingsFileBytes) throw Error(path, "settings file is larger than 16 MiB");
  std::string text(std::size_t(size), '\0');
  in.seekg(0);
  in.read(text.data(), size);
  if (in.gcount() != size) throw Error(path, "cannot read the whole file");
  return settingsFromJson(text, path, base);
}

}  // namespace lightlab

#include "settings.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "error.hpp"
#include "png_io.hpp"

namespace lightlab {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;  // written in a reading order: version, light, ...

constexpr int kSettingsVersion = 1;
constexpr float kMaxIntensity = 10.0f;  // far past white; larger values are typos, not looks
constexpr int kMaxOutputSide =
    65536;  // a sanity bound; the context's GL_MAX_RENDERBUFFER_SIZE is checked at render time
constexpr std::uintmax_t kMaxSettingsFileBytes = 16u << 20;

// Enum tables: one place for the names used in JSON, on the command line and in the UI.
constexpr std::pair<NormalMode, const char*> kNormalModes[] = {
    {NormalMode::File, "file"}, {NormalMode::Face, "face"}, {NormalMode::Vertex, "vertex"}};
constexpr std::pair<Weighting, const char*> kWeightings[] = {{Weighting::Uniform, "uniform"},
                                                             {Weighting::Area, "area"},
                                                             {Weighting::Angle, "angle"},
                                                             {Weighting::Max, "max"}};
constexpr std::pair<Shading, const char*> kShadings[] = {{Shading::Fragment, "fragment"},
                                                         {Shading::Vertex, "vertex"}};
constexpr std::pair<NormalMatrixMode, const char*> kNormalMatrixModes[] = {
    {NormalMatrixMode::InverseTranspose, "inverse-transpose"}, {NormalMatrixMode::World, "world"}};
constexpr std::pair<ViewMode, const char*> kViewModes[] = {{ViewMode::Combined, "combined"},
                                                           {ViewMode::Ambient, "ambient"},
                                                           {ViewMode::Diffuse, "diffuse"},
                                                           {ViewMode::Cosine, "cosine"},
                                                           {ViewMode::Normals, "normals"}};

template <typename E, std::size_t N>
const char* nameOf(const std::pair<E, const char*> (&table)[N], E v) {
  for (const auto& [value, name] : table)
    if (value == v) return name;
  return "?";
}

template <typename E, std::size_t N>
bool parseName(const std::pair<E, const char*> (&table)[N], const std::string& name, E& out) {
  for (const auto& [value, n] : table) {
    if (name == n) {
      out = value;
      return true;
    }
  }
  return false;
}

template <typename E, std::size_t N>
std::string nameList(const std::pair<E, const char*> (&table)[N]) {
  std::string s;
  for (const auto& entry : table) s += (s.empty() ? "" : ", ") + std::string(entry.second);
  return s;
}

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

OrderedJson toJson(const Settings& s) {
  OrderedJson j = OrderedJson::object();
  j["version"] = kSettingsVersion;
  j["light"] = {{"color", vec(s.light.color)},
                {"ambientIntensity", number(s.light.ambientIntensity)},
                {"direction", vec(s.light.direction)},
                {"diffuseIntensity", number(s.light.diffuseIntensity)}};
  j["normals"] = {{"mode", toString(s.normals.mode)},
                  {"weighting", toString(s.normals.weighting)},
                  {"weld", s.normals.weld},
                  {"creaseDeg", number(s.normals.creaseDeg)}};
  j["shading"] = toString(s.shading);
  j["normalMatrix"] = toString(s.normalMatrix);
  j["view"] = toString(s.view);
  j["arrows"] = {
      {"show", s.arrows.show}, {"length", number(s.arrows.length)}, {"color", vec(s.arrows.color)}};
  j["camera"] = {{"automatic", s.camera.automatic},
                 {"eye", vec(s.camera.eye)},
                 {"target", vec(s.camera.target)},
                 {"up", vec(s.camera.up)},
                 {"fovDeg", number(s.camera.fovDeg)}};
  j["output"] = {{"width", s.output.width}, {"height", s.output.height},
                 {"msaa", s.output.msaa},   {"background", vec(s.output.background)},
                 {"srgb", s.output.srgb},   {"pngCompression", s.output.pngCompression}};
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

// Reads JSON over a Settings; every failure names the field by its dotted path.
class Reader {
 public:
  explicit Reader(const std::string& source) : m_source(source) {}

  [[noreturn]] void fail(const std::string& path, const std::string& reason) const {
    throw Error(m_source, path + ": " + reason);
  }

  using Field = std::pair<const char*, std::function<void(const Json&, const std::string&)>>;

  // Unknown keys are errors: a misspelt "ambientIntensty" silently keeping the default would be
  // a wrong picture with no hint why.
  void object(const Json& j, const std::string& path, const std::vector<Field>& fields) const {
    if (!j.is_object()) fail(path, "expected an object");
    for (const auto& [key, value] : j.items()) {
      const std::string sub = path.empty() ? key : path + "." + key;
      bool known = false;
      for (const auto& f : fields) {
        if (key == f.first) {
          f.second(value, sub);
          known = true;
          break;
        }
      }
      if (!known) {
        std::string list;
        for (const auto& f : fields) list += (list.empty() ? "" : ", ") + std::string(f.first);
        fail(sub, "unknown key (expected one of " + list + ")");
      }
    }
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

  template <typename E, std::size_t N>
  E readEnum(const Json& j, const std::string& path, const std::pair<E, const char*> (&table)[N]) const {
    if (!j.is_string()) fail(path, "expected a string (one of " + nameList(table) + ")");
    E v{};
    if (!parseName(table, j.get<std::string>(), v))
      fail(path, "unknown value \"" + j.get<std::string>() + "\" (expected one of " + nameList(table) + ")");
    return v;
  }

 private:
  const std::string& m_source;
};

void readSettings(const Reader& r, const Json& j, Settings& s) {
  using F = Reader::Field;
  auto num = [&r](float& out) {
    return [&r, &out](const Json& v, const std::string& p) { out = r.readFloat(v, p); };
  };
  auto integer = [&r](int& out) {
    return [&r, &out](const Json& v, const std::string& p) { out = r.readInt(v, p); };
  };
  auto flag = [&r](bool& out) {
    return [&r, &out](const Json& v, const std::string& p) { out = r.readBool(v, p); };
  };
  auto v3 = [&r](glm::vec3& out) {
    return [&r, &out](const Json& v, const std::string& p) { out = r.readVec<3>(v, p); };
  };
  auto v4 = [&r](glm::vec4& out) {
    return [&r, &out](const Json& v, const std::string& p) { out = r.readVec<4>(v, p); };
  };
  auto enumeration = [&r](auto& out, const auto& table) {
    return [&r, &out, &table](const Json& v, const std::string& p) { out = r.readEnum(v, p, table); };
  };

  r.object(
      j, "",
      {F{"version",
         [&r](const Json& v, const std::string& p) {
           const int version = r.readInt(v, p);
           if (version != kSettingsVersion)
             r.fail(p, "unsupported version " + std::to_string(version) + " (this LightLab reads " +
                           std::to_string(kSettingsVersion) + ")");
         }},
       F{"light",
         [&](const Json& v, const std::string& p) {
           r.object(
               v, p,
               {F{"color", v3(s.light.color)}, F{"ambientIntensity", num(s.light.ambientIntensity)},
                F{"direction", v3(s.light.direction)}, F{"diffuseIntensity", num(s.light.diffuseIntensity)}});
         }},
       F{"normals",
         [&](const Json& v, const std::string& p) {
           r.object(v, p,
                    {F{"mode", enumeration(s.normals.mode, kNormalModes)},
                     F{"weighting", enumeration(s.normals.weighting, kWeightings)},
                     F{"weld", flag(s.normals.weld)}, F{"creaseDeg", num(s.normals.creaseDeg)}});
         }},
       F{"shading", enumeration(s.shading, kShadings)},
       F{"normalMatrix", enumeration(s.normalMatrix, kNormalMatrixModes)},
       F{"view", enumeration(s.view, kViewModes)},
       F{"arrows",
         [&](const Json& v, const std::string& p) {
           r.object(v, p,
                    {F{"show", flag(s.arrows.show)}, F{"length", num(s.arrows.length)},
                     F{"color", v3(s.arrows.color)}});
         }},
       F{"camera",
         [&](const Json& v, const std::string& p) {
           r.object(v, p,
                    {F{"automatic", flag(s.camera.automatic)}, F{"eye", v3(s.camera.eye)},
                     F{"target", v3(s.camera.target)}, F{"up", v3(s.camera.up)},
                     F{"fovDeg", num(s.camera.fovDeg)}});
         }},
       F{"output", [&](const Json& v, const std::string& p) {
           r.object(v, p,
                    {F{"width", integer(s.output.width)}, F{"height", integer(s.output.height)},
                     F{"msaa", integer(s.output.msaa)}, F{"background", v4(s.output.background)},
                     F{"srgb", flag(s.output.srgb)}, F{"pngCompression", integer(s.output.pngCompression)}});
         }}});
}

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

// Zero, non-finite, or so large or small that float normalization would fail.
bool usableDirection(const glm::vec3& v) {
  if (!finite(v)) return false;
  const float len2 = glm::dot(v, v);
  return std::isfinite(len2) && len2 > std::numeric_limits<float>::min();
}

std::string str(float v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

}  // namespace

const char* toString(NormalMode v) {
  return nameOf(kNormalModes, v);
}
const char* toString(Weighting v) {
  return nameOf(kWeightings, v);
}
const char* toString(Shading v) {
  return nameOf(kShadings, v);
}
const char* toString(NormalMatrixMode v) {
  return nameOf(kNormalMatrixModes, v);
}
const char* toString(ViewMode v) {
  return nameOf(kViewModes, v);
}
bool fromString(const std::string& name, NormalMode& out) {
  return parseName(kNormalModes, name, out);
}
bool fromString(const std::string& name, Weighting& out) {
  return parseName(kWeightings, name, out);
}
bool fromString(const std::string& name, Shading& out) {
  return parseName(kShadings, name, out);
}
bool fromString(const std::string& name, NormalMatrixMode& out) {
  return parseName(kNormalMatrixModes, name, out);
}
bool fromString(const std::string& name, ViewMode& out) {
  return parseName(kViewModes, name, out);
}

std::string settingsToJson(const Settings& settings) {
  // ASCII only, so the text fits a PNG tEXt chunk (Latin-1) unchanged.
  return inlineFlatArrays(toJson(settings).dump(2, ' ', true)) + "\n";
}

Settings settingsFromJson(const std::string& json, const std::string& source, const Settings& base) {
  Json j;
  try {
    j = Json::parse(json);
  } catch (const Json::exception& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix; keep its line and column.
    std::string what = e.what();
    const auto close = what.find("] ");
    if (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) what.erase(0, close + 2);
    throw Error(source, "invalid JSON: " + what);
  }
  if (!j.is_object()) throw Error(source, "expected a JSON object");
  Settings s = base;
  readSettings(Reader(source), j, s);
  validateSettings(s, source);
  return s;
}

void validateSettings(const Settings& s, const std::string& source) {
  auto fail = [&source](const std::string& reason) { throw Error(source, reason); };
  auto intensity = [&](float v, const char* name) {
    if (!(std::isfinite(v) && v >= 0.0f && v <= kMaxIntensity))
      fail(std::string(name) + " must be between 0 and " + str(kMaxIntensity) + " (got " + str(v) + ")");
  };
  auto colour = [&](const auto& c, const char* name) {
    if (!finite(c) || !nonNegative(c)) fail(std::string(name) + " must be finite and not negative");
  };

  if (!usableDirection(s.light.direction)) fail("light direction must be a non-zero finite vector");
  colour(s.light.color, "light.color");
  intensity(s.light.ambientIntensity, "light.ambientIntensity");
  intensity(s.light.diffuseIntensity, "light.diffuseIntensity");

  if (!(s.normals.creaseDeg >= 0.0f && s.normals.creaseDeg <= 180.0f))
    fail("normals.creaseDeg must be between 0 and 180 (got " + str(s.normals.creaseDeg) + ")");

  if (!(std::isfinite(s.arrows.length) && s.arrows.length > 0.0f))
    fail("arrows.length must be a positive finite number (got " + str(s.arrows.length) + ")");
  colour(s.arrows.color, "arrows.color");

  const CameraSettings& c = s.camera;
  if (!finite(c.eye) || !finite(c.target) || !finite(c.up)) fail("camera eye, target and up must be finite");
  if (!(c.fovDeg > 1.0f && c.fovDeg < 179.0f))
    fail("camera.fovDeg must be between 1 and 179 degrees (got " + str(c.fovDeg) + ")");
  if (!c.automatic) {
    if (!usableDirection(c.target - c.eye)) fail("camera.eye and camera.target must differ");
    if (!usableDirection(c.up)) fail("camera.up must be a non-zero vector");
    const glm::vec3 axis = glm::cross(glm::normalize(c.target - c.eye), glm::normalize(c.up));
    if (glm::length(axis) < 1e-4f) fail("camera.up must not be parallel to the view direction");
  }

  const OutputSettings& o = s.output;
  if (o.width < 1 || o.width > kMaxOutputSide || o.height < 1 || o.height > kMaxOutputSide)
    fail("output size must be 1.." + std::to_string(kMaxOutputSide) + " per side (got " +
         std::to_string(o.width) + "x" + std::to_string(o.height) + ")");
  static constexpr int kMsaa[] = {0, 1, 2, 4, 8, 16};
  if (std::find(std::begin(kMsaa), std::end(kMsaa), o.msaa) == std::end(kMsaa))
    fail("output.msaa must be 0, 1, 2, 4, 8 or 16 (got " + std::to_string(o.msaa) + ")");
  if (!finite(o.background) || !nonNegative(o.background) || o.background.w > 1.0f)
    fail("output.background must be finite, not negative, with alpha at most 1");
  if (o.pngCompression < 0 || o.pngCompression > 9)
    fail("output.pngCompression must be 0-9 (got " + std::to_string(o.pngCompression) + ")");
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

#include "presets.hpp"

#include <fstream>
#include <iterator>
#include <lightlab/lightlab_assets.hpp>
#include <nlohmann/json.hpp>
#include <utility>

#include "atomic_file.hpp"
#include "error.hpp"

namespace lightlab {

namespace {

using nlohmann::json;

struct Embedded {
  const char* id;
  const std::string_view* text;
};

// The menu's order: from the seed's demo through the single terms to the mistakes worth seeing.
const Embedded kPresets[] = {
    {"seed_demo", &embedded::k_seed_demo_json},
    {"ambient_only", &embedded::k_ambient_only_json},
    {"diffuse_only", &embedded::k_diffuse_only_json},
    {"grazing_light", &embedded::k_grazing_light_json},
    {"normal_matrix", &embedded::k_normal_matrix_json},
    {"gouraud_vs_phong", &embedded::k_gouraud_vs_phong_json},
    {"face_vs_vertex", &embedded::k_face_vs_vertex_json},
};

const std::pair<const char*, const std::string_view*> kAssets[] = {
    {"squashed_sphere.gltf", &embedded::k_squashed_sphere_gltf},
};

// A split mode or difference by its table's name (split_view.cpp).
template <typename T>
T named(const std::string& name, const std::string& source, const char* what) {
  T value{};
  if (!enumFromName(name, value)) throw Error(source, std::string("unknown ") + what + " '" + name + "'");
  return value;
}

std::string text(const json& j, const char* key, const std::string& source) {
  if (!j.contains(key) || !j[key].is_string() || j[key].get<std::string>().empty())
    throw Error(source, std::string("'") + key + "' must be a non-empty string");
  return j[key].get<std::string>();
}

}  // namespace

Preset parsePreset(std::string_view jsonText, const std::string& id) {
  const std::string source = "preset " + id;
  json j;
  try {
    j = json::parse(jsonText);
  } catch (const json::exception& e) {
    throw Error(source, std::string("malformed JSON: ") + e.what());
  }
  if (!j.is_object()) throw Error(source, "expected an object");
  Preset p;
  p.id = id;
  p.name = text(j, "name", source);
  p.explanation = text(j, "explanation", source);
  p.model = text(j, "model", source);
  if (p.model.rfind("builtin:", 0) != 0 && p.model.rfind("asset:", 0) != 0)
    throw Error(source, "'model' must be builtin:NAME or asset:FILE");
  if (!j.contains("settings") || !j["settings"].is_object())
    throw Error(source, "'settings' must be an object");
  p.settings = settingsFromJson(j["settings"].dump(), source, Settings{});
  if (j.contains("split")) {
    const json& s = j["split"];
    if (!s.is_object()) throw Error(source, "'split' must be an object");
    p.splitMode = named<SplitMode>(text(s, "mode", source), source, "split mode");
    p.splitDifference = named<SplitDifference>(text(s, "difference", source), source, "split difference");
  }
  return p;
}

const std::vector<Preset>& lessonPresets() {
  static const std::vector<Preset> presets = [] {
    std::vector<Preset> all;
    for (const Embedded& e : kPresets) all.push_back(parsePreset(*e.text, e.id));
    return all;
  }();
  return presets;
}

std::string presetModelSource(const Preset& preset, const std::filesystem::path& dir) {
  if (preset.model.rfind("asset:", 0) != 0) return preset.model;
  const std::string file = preset.model.substr(6);
  for (const auto& [name, bytes] : kAssets) {
    if (file != name) continue;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    const std::filesystem::path path = dir / name;
    std::ifstream in(path, std::ios::binary);
    const std::string current((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (current != *bytes) writeFileAtomically(path.string(), *bytes);
    return path.string();
  }
  throw Error("preset " + preset.id, "unknown asset '" + file + "'");
}

}  // namespace lightlab

#include "lights.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "gltf_export.hpp"
#include "quote.hpp"

namespace lightlab::gltf {
namespace {

// The settings' own bounds (settings_schema.cpp): a file's value beyond them is clamped, with a warning.
constexpr float kMaxIntensity = 10.0f;

// Not the conversion's walk: that one fails the load on a bad node, and a light must never do so.
std::optional<glm::dmat4> localMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3) m = glm::translate(m, glm::make_vec3(node.translation.data()));
  if (node.rotation.size() == 4) {
    const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double len = glm::length(q);
    if (!(len > 0.0) || !std::isfinite(len)) return std::nullopt;
    m *= glm::mat4_cast(q / len);
  }
  if (node.scale.size() == 3) m = glm::scale(m, glm::make_vec3(node.scale.data()));
  return m;
}

int lightIndex(const tinygltf::Node& node, std::size_t lights) {
  const auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end() || !ext->second.IsObject() || !ext->second.Get("light").IsNumber())
    return -1;
  const int index = ext->second.Get("light").GetNumberAsInt();
  return index >= 0 && std::size_t(index) < lights ? index : -1;
}

// The first node (depth first from the default scene's roots) that carries a directional light, with its
// world matrix; a node whose matrix is not usable is skipped with a warning.
std::optional<std::pair<int, glm::dmat4>> findDirectional(const tinygltf::Model& model) {
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const std::size_t s = model.defaultScene >= 0 ? std::size_t(model.defaultScene) : 0;
    if (s < model.scenes.size()) roots = model.scenes[s].nodes;
  }
  std::vector<std::pair<int, glm::dmat4>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::dmat4(1.0));
  std::size_t visited = 0;
  while (!stack.empty() && visited++ <= model.nodes.size()) {  // validation ruled out loops; stay bounded
    const auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || std::size_t(index) >= model.nodes.size()) continue;
    const tinygltf::Node& node = model.nodes[std::size_t(index)];
    const std::optional<glm::dmat4> local = localMatrix(node);
    if (!local) continue;
    const glm::dmat4 world = parent * *local;
    const int light = lightIndex(node, model.lights.size());
    if (light >= 0 && model.lights[std::size_t(light)].type == "directional")
      return std::make_pair(light, world);
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.emplace_back(*it, world);
  }
  return std::nullopt;
}

bool readVec3(const tinygltf::Value& v, glm::vec3& out) {
  if (!v.IsArray() || v.ArrayLen() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    if (!v.Get(i).IsNumber()) return false;
    out[i] = float(v.Get(i).GetNumberAsDouble());
    if (!std::isfinite(out[i])) return false;
  }
  return true;
}

bool readNumber(const tinygltf::Value& v, float lo, float hi, float& out) {
  if (!v.IsNumber()) return false;
  const double d = v.GetNumberAsDouble();
  if (!(d >= lo && d <= hi)) return false;
  out = float(d);
  return true;
}

// LightLab's own values from extras.lightlabLight; false (with the reason) where they are malformed.
bool readExtras(const tinygltf::Value& extras, DirectionalLight& out, std::string& why) {
  const tinygltf::Value& v = extras.Get("lightlabLight");
  DirectionalLight l;
  if (!v.IsObject())
    why = "is not an object";
  else if (!readVec3(v.Get("direction"), l.direction) || glm::length(l.direction) == 0.0f)
    why = "direction is not 3 finite numbers, not all zero";
  else if (!readVec3(v.Get("color"), l.color) || (glm::any(glm::lessThan(l.color, glm::vec3(0.0f))) ||
                                                  glm::any(glm::greaterThan(l.color, glm::vec3(1.0f)))))
    why = "color is not 3 numbers in 0..1";
  else if (!readNumber(v.Get("ambientIntensity"), 0.0f, kMaxIntensity, l.ambientIntensity))
    why = "ambientIntensity is not a number in 0..10";
  else if (!readNumber(v.Get("diffuseIntensity"), 0.0f, kMaxIntensity, l.diffuseIntensity))
    why = "diffuseIntensity is not a number in 0..10";
  if (!why.empty()) return false;
  out = l;
  return true;
}

}  // namespace

void importLights(const tinygltf::Model& model, Scene& scene) {
  const auto found = findDirectional(model);
  if (!found) return;
  const tinygltf::Light& src = model.lights[std::size_t(found->first)];
  const std::string label = "light " + std::to_string(found->first);
  auto warn = [&](const std::string& what) {
    scene.warnings.push_back("KHR_lights_punctual " + label + " " + what);
  };

  // In double: a node scaled by 1e-30 still has a direction.
  glm::dvec3 dir = glm::dmat3(found->second) * glm::dvec3(0.0, 0.0, -1.0);
  const double len = glm::length(dir);
  if (!(len > 0.0) || !std::isfinite(len)) {
    warn("has no usable direction (its node's transform is singular); the light is not used");
    return;
  }
  FileLight file;
  file.name = src.name.empty() ? label : src.name;
  DirectionalLight& l = file.light;
  l.direction = glm::vec3(dir / len);
  if (src.color.size() == 3 && std::isfinite(src.color[0] + src.color[1] + src.color[2]) &&
      src.color[0] >= 0 && src.color[1] >= 0 && src.color[2] >= 0) {
    l.color =
        glm::min(glm::vec3(float(src.color[0]), float(src.color[1]), float(src.color[2])), glm::vec3(1.0f));
  } else if (!src.color.empty()) {
    warn("color is not 3 numbers >= 0; white is used");
  }
  if (std::isfinite(src.intensity) && src.intensity >= 0.0) {
    l.diffuseIntensity = luxToDiffuse(src.intensity);
    if (l.diffuseIntensity > kMaxIntensity) {
      warn("intensity " + std::to_string(src.intensity) +
           " lux is past LightLab's diffuse range; clamped to " + std::to_string(int(kMaxIntensity)));
      l.diffuseIntensity = kMaxIntensity;
    }
  } else {
    warn("intensity is not a number >= 0; the default is used");
  }

  if (src.extras.IsObject() && src.extras.Has("lightlabLight")) {
    DirectionalLight exact;
    std::string why;
    if (!readExtras(src.extras, exact, why)) {
      warn("extras.lightlabLight " + why + "; the standard fields are used");
    } else if (glm::dot(glm::normalize(glm::dvec3(exact.direction)), dir / len) > 1.0 - 1e-6) {
      file.light = exact;  // LightLab wrote it, and nobody has turned the light since
      file.exact = true;
    }
  }
  scene.fileLight = std::move(file);
}

}  // namespace lightlab::gltf

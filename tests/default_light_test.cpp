// The light a model opens with (render/scene/default_light.hpp) and the file light it can come from
// (KHR_lights_punctual, read by the loader): the seed's pyramid keeps its light, a face-on model gets a
// key light that lights its front, a file's light wins, and a malformed light is a warning.
#include "default_light.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "gltf_export.hpp"
#include "scene_source.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

void writeJson(const std::string& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(2);
}

// builtin:plane exported with `light`, its JSON handed to `edit`, written back under `name`.
template <typename Edit>
std::string planeWithLight(const std::string& name, const DirectionalLight& light, Edit edit) {
  const std::string path = test::outputPath("default_light", name);
  Settings s;
  s.light = light;
  exportGltf(path, loadScene("builtin:plane"), s);
  nlohmann::json j = readJson(path);
  edit(j);
  writeJson(path, j);
  return path;
}

nlohmann::json& lightOf(nlohmann::json& j) {
  return j["extensions"]["KHR_lights_punctual"]["lights"][0];
}

nlohmann::json& lightNodeOf(nlohmann::json& j) {
  for (auto& n : j["nodes"])
    if (n.contains("extensions")) return n;
  throw std::runtime_error("no light node");
}

TEST(DefaultLight, PyramidKeepsTheSeedsLight) {
  const Scene pyramid = loadScene("builtin:pyramid");
  const InitialLight l = initialLight(pyramid, DirectionalLight{});
  EXPECT_EQ(l.light, DirectionalLight{});
  EXPECT_EQ(l.light.direction, glm::vec3(1.0f, 0.0f, 0.0f));
  EXPECT_TRUE(l.note.empty());
}

TEST(DefaultLight, FaceOnBoxLitOnItsFrontFromUpperLeft) {
  const Scene cube = loadScene("builtin:cube");
  DirectionalLight base;
  base.ambientIntensity = 0.25f;
  const InitialLight l = initialLight(cube, base);
  EXPECT_TRUE(l.note.empty());
  EXPECT_EQ(l.light.ambientIntensity, 0.25f);  // only the direction changes
  EXPECT_EQ(l.light.diffuseIntensity, base.diffuseIntensity);
  // The cube's front face, found from its geometry: the triangle whose normal points most to +Z (the
  // default camera's side).
  const Mesh& m = cube.meshes.at(0);
  glm::vec3 front(0.0f);
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                    c = m.positions[m.indices[t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    if (n.z > front.z) front = n;
  }
  ASSERT_GT(front.z, 0.99f);
  const float cosFront = glm::dot(front, -glm::normalize(l.light.direction));
  EXPECT_GT(cosFront, 0.5f);  // cos 40 x cos 35 = 0.63: well lit, not grazing
  EXPECT_NEAR(cosFront, std::cos(40.0 * kPi / 180.0) * std::cos(35.0 * kPi / 180.0), 1e-5);
  // From the upper left: the light comes from -X and +Y, i.e. travels toward +X and -Y.
  const glm::vec3 from = -l.light.direction;
  EXPECT_NEAR(std::asin(double(from.y)) * 180.0 / kPi, 35.0, 1e-4);
  EXPECT_NEAR(std::atan2(double(from.x), double(from.z)) * 180.0 / kPi, -40.0, 1e-4);
  EXPECT_NEAR(glm::length(l.light.direction), 1.0f, 1e-6f);
}

TEST(DefaultLight, FileLightWins) {
  // Standard fields only (no LightLab extras): a node turned -90 degrees about X points its -Z down.
  const std::string path = planeWithLight("standard.gltf", DirectionalLight{}, [](nlohmann::json& j) {
    nlohmann::json& light = lightOf(j);
    light.erase("extras");
    light["name"] = "Sun";
    light["color"] = {1.0, 0.5, 0.25};
    light["intensity"] = 0.5 * 683.0 * kPi;
    lightNodeOf(j)["rotation"] = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
  });
  const Scene scene = loadScene(path);
  ASSERT_TRUE(scene.fileLight.has_value());
  EXPECT_FALSE(scene.fileLight->exact);
  DirectionalLight base;
  base.ambientIntensity = 0.3f;
  const InitialLight l = initialLight(scene, base);
  EXPECT_NEAR(l.light.direction.x, 0.0f, 1e-6f);
  EXPECT_NEAR(l.light.direction.y, -1.0f, 1e-6f);
  EXPECT_NEAR(l.light.direction.z, 0.0f, 1e-6f);
  EXPECT_EQ(l.light.color, glm::vec3(1.0f, 0.5f, 0.25f));
  EXPECT_NEAR(l.light.diffuseIntensity, 0.5f, 1e-6f);
  EXPECT_EQ(l.light.ambientIntensity, 0.3f);  // the standard has no ambient: the editor's stays
  EXPECT_EQ(l.note, "light from the file: \"Sun\"");
  EXPECT_TRUE(scene.warnings.empty());
}

TEST(DefaultLight, LightLabRoundTripIsExact) {
  DirectionalLight set;
  set.direction = {0.1f, -0.7f, -0.3f};  // not unit: kept as set
  set.color = {0.2f, 0.9f, 0.33f};
  set.ambientIntensity = 0.15f;
  set.diffuseIntensity = 0.73f;
  const std::string path = planeWithLight("roundtrip.gltf", set, [](nlohmann::json&) {});
  const Scene scene = loadScene(path);
  ASSERT_TRUE(scene.fileLight.has_value());
  EXPECT_TRUE(scene.fileLight->exact);
  EXPECT_EQ(scene.fileLight->light, set);
  EXPECT_EQ(initialLight(scene, DirectionalLight{}).light, set);
}

TEST(DefaultLight, TurnedLightOverridesStaleExtras) {
  // Someone turned the light node after LightLab wrote it: the node's direction is the truth.
  DirectionalLight set;
  set.direction = {0.0f, 0.0f, -1.0f};
  const std::string path = planeWithLight("turned.gltf", set, [](nlohmann::json& j) {
    lightNodeOf(j)["rotation"] = {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)};
  });
  const Scene scene = loadScene(path);
  ASSERT_TRUE(scene.fileLight.has_value());
  EXPECT_FALSE(scene.fileLight->exact);
  EXPECT_NEAR(scene.fileLight->light.direction.y, -1.0f, 1e-6f);
}

void expectOneWarning(const Scene& scene, const std::string& part) {
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find(part), std::string::npos) << scene.warnings[0];
  EXPECT_EQ(scene.warnings[0].find('\n'), std::string::npos);
}

TEST(DefaultLight, MalformedLightIsAWarning) {
  const Scene badColor =
      loadScene(planeWithLight("bad_color.gltf", DirectionalLight{}, [](nlohmann::json& j) {
        lightOf(j).erase("extras");
        lightOf(j)["color"] = {1.0, 0.5};
      }));
  expectOneWarning(badColor, "color");
  ASSERT_TRUE(badColor.fileLight.has_value());
  EXPECT_EQ(badColor.fileLight->light.color, glm::vec3(1.0f));

  const Scene badExtras =
      loadScene(planeWithLight("bad_extras.gltf", DirectionalLight{}, [](nlohmann::json& j) {
        lightOf(j)["extras"]["lightlabLight"]["diffuseIntensity"] = "bright";
      }));
  expectOneWarning(badExtras, "extras.lightlabLight diffuseIntensity");
  ASSERT_TRUE(badExtras.fileLight.has_value());
  EXPECT_FALSE(badExtras.fileLight->exact);
  EXPECT_NEAR(badExtras.fileLight->light.diffuseIntensity, 0.8f, 1e-6f);  // from the lux, mapped back

  const Scene flat = loadScene(planeWithLight("singular.gltf", DirectionalLight{}, [](nlohmann::json& j) {
    lightNodeOf(j)["scale"] = {1.0, 1.0, 0.0};
  }));
  expectOneWarning(flat, "no usable direction");
  EXPECT_FALSE(flat.fileLight.has_value());
  EXPECT_EQ(initialLight(flat, DirectionalLight{}).light.direction, keyLightDirection());

  const Scene dim = loadScene(planeWithLight("negative.gltf", DirectionalLight{}, [](nlohmann::json& j) {
    lightOf(j).erase("extras");
    lightOf(j)["intensity"] = -5.0;
  }));
  expectOneWarning(dim, "intensity");
}

TEST(DefaultLight, PointLightsAreNotDirectional) {
  const Scene scene = loadScene(planeWithLight("point.gltf", DirectionalLight{},
                                               [](nlohmann::json& j) { lightOf(j)["type"] = "point"; }));
  EXPECT_FALSE(scene.fileLight.has_value());
  EXPECT_EQ(initialLight(scene, DirectionalLight{}).light.direction, keyLightDirection());
}

}  // namespace
}  // namespace lightlab

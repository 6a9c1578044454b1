#include "gltf_export.hpp"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "error.hpp"
#include "test_output.hpp"

namespace lightlab {
namespace {

namespace fs = std::filesystem;

std::string outPath(const std::string& name) {
  return test::outputPath("gltf_export", name);
}

// A unit quad in z = 0 facing +Z (two triangles), textured and coloured, placed twice: as is, and
// mirrored in X and moved.
Scene quadScene() {
  Scene scene;
  scene.source = "test:quad";
  Mesh quad;
  quad.name = "quad";
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  quad.texcoords = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  quad.colors = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}};
  quad.indices = {0, 1, 2, 0, 2, 3};
  quad.material = 0;
  scene.meshes.push_back(quad);

  Material mat;
  mat.baseColorFactor = {0.8f, 0.6f, 0.4f, 1.0f};
  mat.baseColorTexture = 0;
  mat.doubleSided = true;
  scene.materials.push_back(mat);

  Image img;
  img.name = "checker";
  img.width = 2;
  img.height = 2;
  img.rgba = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128};
  img.srgb = true;
  scene.images.push_back(img);

  scene.instances.push_back({0, glm::mat4(1.0f)});
  const glm::mat4 mirrored =
      glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, 0.5f, -1.0f)), glm::vec3(-1.0f, 1.0f, 1.0f));
  scene.instances.push_back({0, mirrored});
  scene.bounds = computeWorldBounds(scene);
  return scene;
}

tinygltf::Model load(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = path.size() > 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(warn.empty()) << warn;
  return model;
}

// An accessor's elements as floats (or uint32 indices), honouring byteStride and offsets.
template <typename T, int N>
std::vector<glm::vec<N, T>> readAccessor(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors.at(std::size_t(index));
  const tinygltf::BufferView& v = m.bufferViews.at(std::size_t(a.bufferView));
  const tinygltf::Buffer& b = m.buffers.at(std::size_t(v.buffer));
  const std::size_t elem = sizeof(T) * N;
  const std::size_t stride = v.byteStride ? v.byteStride : elem;
  EXPECT_LE(v.byteOffset + a.byteOffset + stride * (a.count - 1) + elem, b.data.size());
  EXPECT_EQ((v.byteOffset + a.byteOffset) % sizeof(T), 0u) << "misaligned accessor";
  std::vector<glm::vec<N, T>> out(a.count);
  for (std::size_t i = 0; i < a.count; ++i)
    std::memcpy(&out[i], b.data.data() + v.byteOffset + a.byteOffset + stride * i, elem);
  return out;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& m, int index) {
  EXPECT_EQ(m.accessors.at(std::size_t(index)).componentType, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  std::vector<std::uint32_t> out;
  for (const auto& v : readAccessor<std::uint32_t, 1>(m, index)) out.push_back(v.x);
  return out;
}

const tinygltf::Node* lightNode(const tinygltf::Model& m) {
  for (const auto& n : m.nodes)
    if (n.extensions.count("KHR_lights_punctual")) return &n;
  return nullptr;
}

glm::dvec3 rotate(const std::vector<double>& q, const glm::dvec3& v) {
  const glm::dvec3 u(q[0], q[1], q[2]);
  const double w = q[3];
  return 2.0 * glm::dot(u, v) * u + (w * w - glm::dot(u, u)) * v + 2.0 * w * glm::cross(u, v);
}

// The exported quad's mesh: every attribute as the scene has it, in the same order.
void expectQuadMesh(const tinygltf::Model& m, const Scene& scene) {
  ASSERT_EQ(m.meshes.size(), 1u);
  ASSERT_EQ(m.meshes[0].primitives.size(), 1u);
  const tinygltf::Primitive& p = m.meshes[0].primitives[0];
  EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
  ASSERT_TRUE(p.attributes.count("POSITION"));
  ASSERT_TRUE(p.attributes.count("NORMAL"));
  ASSERT_TRUE(p.attributes.count("TEXCOORD_0"));
  ASSERT_TRUE(p.attributes.count("COLOR_0"));

  const auto pos = readAccessor<float, 3>(m, p.attributes.at("POSITION"));
  ASSERT_EQ(pos.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(pos[i], scene.meshes[0].positions[i]);  // order kept
  const tinygltf::Accessor& pa = m.accessors[std::size_t(p.attributes.at("POSITION"))];
  EXPECT_EQ(pa.minValues, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(pa.maxValues, (std::vector<double>{1, 1, 0}));
  for (const auto& n : readAccessor<float, 3>(m, p.attributes.at("NORMAL"))) EXPECT_EQ(n, glm::vec3(0, 0, 1));
  const auto uv = readAccessor<float, 2>(m, p.attributes.at("TEXCOORD_0"));
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(uv[i], scene.meshes[0].texcoords[i]);
  const auto col = readAccessor<float, 4>(m, p.attributes.at("COLOR_0"));
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(col[i], scene.meshes[0].colors[i]);
  EXPECT_EQ(readIndices(m, p.indices), scene.meshes[0].indices);
}

void expectQuadMaterial(const tinygltf::Model& m, const Scene& scene) {
  // The material and its embedded texture.
  const tinygltf::Primitive& p = m.meshes[0].primitives[0];
  ASSERT_EQ(p.material, 0);
  const tinygltf::Material& mat = m.materials.at(0);
  EXPECT_EQ(float(mat.pbrMetallicRoughness.baseColorFactor[0]), 0.8f);  // the same float again
  EXPECT_TRUE(mat.doubleSided);
  const int tex = mat.pbrMetallicRoughness.baseColorTexture.index;
  ASSERT_GE(tex, 0);
  const tinygltf::Image& img = m.images.at(std::size_t(m.textures.at(std::size_t(tex)).source));
  EXPECT_EQ(img.mimeType, "image/png");
  EXPECT_EQ(img.width, 2);
  EXPECT_EQ(img.height, 2);
  ASSERT_EQ(img.image.size(), 16u);
  EXPECT_EQ(img.image, scene.images[0].rgba);
}

void expectQuadNodes(const tinygltf::Model& m, const Scene& scene) {
  // Nodes: identity instance has no matrix, the mirrored one has its matrix column-major.
  ASSERT_EQ(m.scenes.size(), 1u);
  ASSERT_EQ(m.nodes.size(), 3u);
  EXPECT_EQ(m.scenes[0].nodes.size(), 3u);
  EXPECT_EQ(m.nodes[0].mesh, 0);
  EXPECT_TRUE(m.nodes[0].matrix.empty());
  EXPECT_EQ(m.nodes[1].mesh, 0);
  ASSERT_EQ(m.nodes[1].matrix.size(), 16u);
  const glm::mat4& w = scene.instances[1].world;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_EQ(m.nodes[1].matrix[std::size_t(c * 4 + r)], w[c][r]);
  EXPECT_EQ(m.nodes[1].matrix[0], -1.0);
  EXPECT_EQ(m.nodes[1].matrix[12], 3.0);
}

void expectLight(const tinygltf::Model& m) {
  // The light.
  EXPECT_NE(std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), "KHR_lights_punctual"),
            m.extensionsUsed.end());
  ASSERT_EQ(m.lights.size(), 1u);
  const tinygltf::Light& l = m.lights[0];
  EXPECT_EQ(l.type, "directional");
  EXPECT_NEAR(l.intensity, 0.7 * 683.0 * 3.14159265358979, 1e-3);  // diffuse x pi W/m^2 x 683 lm/W
  ASSERT_EQ(l.color.size(), 3u);
  EXPECT_NEAR(l.color[1], 0.9, 1e-6);
  ASSERT_TRUE(l.extras.Has("ambientIntensity"));
  EXPECT_NEAR(l.extras.Get("ambientIntensity").GetNumberAsDouble(), 0.15, 1e-6);
  ASSERT_TRUE(l.extras.Has("lightlab"));
  EXPECT_EQ(l.extras.Get("lightlab").Get("normals").Get("mode").Get<std::string>(), "file");
  const tinygltf::Node* ln = lightNode(m);
  ASSERT_NE(ln, nullptr);
  EXPECT_EQ(ln->extensions.at("KHR_lights_punctual").Get("light").GetNumberAsInt(), 0);
  ASSERT_EQ(ln->rotation.size(), 4u);
  const glm::dvec3 d = rotate(ln->rotation, {0, 0, -1});
  EXPECT_NEAR(d.x, 0.0, 1e-9);
  EXPECT_NEAR(d.y, -1.0, 1e-9);
  EXPECT_NEAR(d.z, 0.0, 1e-9);
}

TEST(GltfExport, WritesMeshesNodesMaterialsAndLight) {
  Settings settings;
  settings.light.color = {1.0f, 0.9f, 0.8f};
  settings.light.diffuseIntensity = 0.7f;
  settings.light.ambientIntensity = 0.15f;
  settings.light.direction = {0.0f, -2.0f, 0.0f};
  settings.normals.mode = NormalMode::File;
  const Scene scene = quadScene();

  for (const std::string name : {"quad.gltf", "quad.glb"}) {
    SCOPED_TRACE(name);
    const std::string path = outPath(name);
    exportGltf(path, scene, settings);
    const tinygltf::Model m = load(path);

    expectQuadMesh(m, scene);
    if (HasFatalFailure()) return;
    expectQuadMaterial(m, scene);
    expectQuadNodes(m, scene);
    expectLight(m);
  }
}

TEST(GltfExport, LightNodeRotationTakesMinusZToTheDirection) {
  const Scene scene = quadScene();
  const glm::vec3 directions[] = {{0, 0, 1},       {0, 0, -1},    {1, 0, 0},           {0, 1, 0},
                                  {0, -1, 0},      {1, 2, 3},     {-0.3f, 0.2f, 5.0f}, {1e-4f, 0, 1},
                                  {0, 1e-30f, -1}, {0, -1e-6f, 1}};
  int i = 0;
  for (const glm::vec3& dir : directions) {
    SCOPED_TRACE(testing::Message() << "direction " << dir.x << " " << dir.y << " " << dir.z);
    Settings settings;
    settings.light.direction = dir;
    const std::string path = outPath("light" + std::to_string(i++) + ".gltf");
    exportGltf(path, scene, settings);
    const tinygltf::Model m = load(path);
    const tinygltf::Node* ln = lightNode(m);
    ASSERT_NE(ln, nullptr);
    ASSERT_EQ(ln->rotation.size(), 4u);
    const auto& q = ln->rotation;
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-9);
    const glm::dvec3 got = rotate(q, {0, 0, -1});
    const glm::dvec3 want = glm::normalize(glm::dvec3(dir));
    EXPECT_NEAR(got.x, want.x, 1e-10);
    EXPECT_NEAR(got.y, want.y, 1e-10);
    EXPECT_NEAR(got.z, want.z, 1e-10);
  }
}

TEST(GltfExport, FaceModeSplitsVertices) {
  Settings settings;
  settings.normals.mode = NormalMode::Face;
  Scene scene = quadScene();
  scene.meshes[0].normals.clear();
  const std::string path = outPath("face.glb");
  exportGltf(path, scene, settings);
  const tinygltf::Model m = load(path);
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  const auto pos = readAccessor<float, 3>(m, p.attributes.at("POSITION"));
  EXPECT_EQ(pos.size(), 6u);  // 3 per triangle
  EXPECT_EQ(readIndices(m, p.indices).size(), 6u);
  for (const auto& n : readAccessor<float, 3>(m, p.attributes.at("NORMAL"))) {
    EXPECT_NEAR(n.x, 0.0f, 1e-6f);
    EXPECT_NEAR(n.y, 0.0f, 1e-6f);
    EXPECT_NEAR(n.z, 1.0f, 1e-6f);
  }
}

TEST(GltfExport, VertexModeKeepsVertexOrder) {
  Settings settings;
  settings.normals.mode = NormalMode::Vertex;
  Scene scene = quadScene();
  // Fold the quad along its diagonal so smoothed normals differ from the file's.
  scene.meshes[0].positions[3].z = 1.0f;
  scene.meshes[0].normals.clear();
  const std::string path = outPath("vertex.gltf");
  exportGltf(path, scene, settings);
  const tinygltf::Model m = load(path);
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  const auto pos = readAccessor<float, 3>(m, p.attributes.at("POSITION"));
  ASSERT_EQ(pos.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(pos[i], scene.meshes[0].positions[i]);
  EXPECT_EQ(readIndices(m, p.indices), scene.meshes[0].indices);
  const tinygltf::Accessor& pa = m.accessors[std::size_t(p.attributes.at("POSITION"))];
  EXPECT_EQ(pa.maxValues, (std::vector<double>{1, 1, 1}));
  // The normals in use, computed here: uniform weighting (the default) averages the unit face normals
  // of the triangles at each vertex, so 0 and 2 (on the fold) take both faces', 1 and 3 their own face's.
  const std::vector<glm::vec3>& q = scene.meshes[0].positions;
  const glm::vec3 flat = glm::normalize(glm::cross(q[1] - q[0], q[2] - q[0]));    // (0, 0, 1)
  const glm::vec3 folded = glm::normalize(glm::cross(q[2] - q[0], q[3] - q[0]));  // (1, -1, 1) / sqrt 3
  const glm::vec3 both = glm::normalize(flat + folded);
  const glm::vec3 want[4] = {both, flat, both, folded};
  const auto normals = readAccessor<float, 3>(m, p.attributes.at("NORMAL"));
  ASSERT_EQ(normals.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(normals[i][c], want[i][c], 1e-6f) << "vertex " << i << " axis " << c;
}

TEST(GltfExport, OptionalAttributesAreLeftOut) {
  Scene scene = quadScene();
  scene.meshes[0].texcoords.clear();
  scene.meshes[0].colors.clear();
  scene.meshes[0].material = -1;
  scene.materials.clear();
  scene.images.clear();
  const std::string path = outPath("bare.gltf");
  exportGltf(path, scene, Settings{});
  const tinygltf::Model m = load(path);
  const tinygltf::Primitive& p = m.meshes.at(0).primitives.at(0);
  EXPECT_FALSE(p.attributes.count("TEXCOORD_0"));
  EXPECT_FALSE(p.attributes.count("COLOR_0"));
  EXPECT_EQ(p.material, -1);
  EXPECT_TRUE(m.images.empty());
}

TEST(GltfExport, ErrorsNameThePath) {
  const Scene scene = quadScene();
  for (const std::string& path : {outPath("model.obj"), outPath("no_such_dir/model.gltf")}) {
    try {
      exportGltf(path, scene, Settings{});
      ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
  Settings zero;
  zero.light.direction = glm::vec3(0.0f);
  EXPECT_THROW(exportGltf(outPath("zero.gltf"), scene, zero), Error);
}

}  // namespace
}  // namespace lightlab

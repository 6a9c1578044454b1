#include "gltf_export.hpp"

#include <stb_image_write.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "atomic_file.hpp"
#include "error.hpp"
#include "normals.hpp"

namespace lightlab {
namespace {

constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

class ModelBuilder {
 public:
  explicit ModelBuilder(const std::string& path) : m_path(path) {
    m_model.buffers.emplace_back();
    m_model.asset.version = "2.0";
    m_model.asset.generator = std::string("LightLab ") + LIGHTLAB_VERSION;
  }

  tinygltf::Model& model() { return m_model; }

  int addBufferView(const void* data, std::size_t bytes, int target) {
    auto& buf = m_model.buffers[0].data;
    buf.resize((buf.size() + 3) & ~std::size_t(3), 0);  // accessors need 4-byte aligned offsets
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buf.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buf.insert(buf.end(), p, p + bytes);
    m_model.bufferViews.push_back(view);
    return int(m_model.bufferViews.size() - 1);
  }

  template <typename T>
  int addAccessor(const std::vector<T>& values, int componentType, int type, int target) {
    tinygltf::Accessor a;
    a.bufferView = addBufferView(values.data(), values.size() * sizeof(T), target);
    a.componentType = componentType;
    a.type = type;
    a.count = values.size();
    m_model.accessors.push_back(a);
    return int(m_model.accessors.size() - 1);
  }

  // Textures are created on first use, so images no material references are not written.
  int texture(const Scene& scene, int image) {
    if (image < 0 || std::size_t(image) >= scene.images.size())
      throw Error(m_path, "material refers to missing image " + std::to_string(image));
    if (m_textures.empty()) m_textures.assign(scene.images.size(), -1);
    if (m_textures[std::size_t(image)] >= 0) return m_textures[std::size_t(image)];

    const Image& img = scene.images[std::size_t(image)];
    if (img.width <= 0 || img.height <= 0 ||
        img.rgba.size() != std::size_t(img.width) * std::size_t(img.height) * 4)
      throw Error(m_path, "image " + std::to_string(image) + " has no valid RGBA8 pixels");
    std::vector<unsigned char> png;
    auto append = [](void* ctx, void* data, int size) {
      auto* out = static_cast<std::vector<unsigned char>*>(ctx);
      const auto* p = static_cast<const unsigned char*>(data);
      out->insert(out->end(), p, p + size);
    };
    if (!stbi_write_png_to_func(append, &png, img.width, img.height, 4, img.rgba.data(), img.width * 4))
      throw Error(m_path, "cannot encode image " + std::to_string(image) + " as PNG");

    // In a bufferView rather than a data URI: the same code serves .gltf (base64 buffer) and .glb.
    tinygltf::Image out;
    out.name = img.name;
    out.mimeType = "image/png";
    out.bufferView = addBufferView(png.data(), png.size(), 0);
    m_model.images.push_back(out);
    tinygltf::Texture tex;
    tex.source = int(m_model.images.size() - 1);
    m_model.textures.push_back(tex);
    m_textures[std::size_t(image)] = int(m_model.textures.size() - 1);
    return m_textures[std::size_t(image)];
  }

 private:
  const std::string& m_path;
  tinygltf::Model m_model;
  std::vector<int> m_textures;  // scene image -> glTF texture, -1 until used
};

tinygltf::Value toValue(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::boolean:
      return tinygltf::Value(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return tinygltf::Value(j.get<int>());
    case nlohmann::json::value_t::number_float:
      return tinygltf::Value(j.get<double>());
    case nlohmann::json::value_t::string:
      return tinygltf::Value(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      tinygltf::Value::Array a;
      for (const auto& e : j) a.push_back(toValue(e));
      return tinygltf::Value(std::move(a));
    }
    case nlohmann::json::value_t::object: {
      tinygltf::Value::Object o;
      for (const auto& [k, v] : j.items()) o[k] = toValue(v);
      return tinygltf::Value(std::move(o));
    }
    default:
      return tinygltf::Value();
  }
}

// The rotation taking the node's -Z (where a glTF directional light points) onto `to` (unit), as
// glTF's [x, y, z, w]. Axis-angle rather than the shortest-arc shortcut (cross(a, b), 1 + dot(a, b)):
// with a = -Z the axis (b.y, -b.x, 0) is exact and atan2 keeps the angle accurate right up to
// b = +Z, where the axis vanishes and any half turn about an axis perpendicular to Z will do.
std::vector<double> rotationFromMinusZ(const glm::dvec3& to) {
  const double sinAngle = std::hypot(to.x, to.y);
  if (sinAngle == 0.0)
    return to.z < 0.0 ? std::vector<double>{0.0, 0.0, 0.0, 1.0} : std::vector<double>{1.0, 0.0, 0.0, 0.0};
  const double half = 0.5 * std::atan2(sinAngle, -to.z);
  const double s = std::sin(half) / sinAngle;
  return {to.y * s, -to.x * s, 0.0, std::cos(half)};
}

// A float's shortest decimal form as a double: 0.9f is written 0.9, not 0.8999999761581421.
double shortest(float f) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, f).ptr;
  double d = double(f);
  std::from_chars(buf, end, d);
  return d;
}

std::vector<double> color3(const glm::vec3& c) {
  return {shortest(c.x), shortest(c.y), shortest(c.z)};
}

bool isIdentity(const glm::mat4& m) {
  return m == glm::mat4(1.0f);
}

std::string lowerExtension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void addMesh(ModelBuilder& b, const Mesh& mesh, const Settings& settings) {
  tinygltf::Model& m = b.model();
  const ShadedMesh shaded = buildShadedMesh(mesh, settings.normals);
  const std::size_t n = shaded.vertices.size();

  std::vector<glm::vec3> positions(n), normals(n);
  std::vector<glm::vec2> texcoords;
  const bool hasTexcoords = !mesh.texcoords.empty();
  if (hasTexcoords) texcoords.resize(n);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (std::size_t i = 0; i < n; ++i) {
    positions[i] = shaded.vertices[i].m_pos;
    normals[i] = shaded.vertices[i].m_normal;
    if (hasTexcoords) texcoords[i] = shaded.vertices[i].m_tex;
    lo = glm::min(lo, positions[i]);
    hi = glm::max(hi, positions[i]);
  }

  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  const int pos = b.addAccessor(positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, kArrayBuffer);
  m.accessors[std::size_t(pos)].minValues = {lo.x, lo.y, lo.z};
  m.accessors[std::size_t(pos)].maxValues = {hi.x, hi.y, hi.z};
  prim.attributes["POSITION"] = pos;
  prim.attributes["NORMAL"] =
      b.addAccessor(normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, kArrayBuffer);
  if (hasTexcoords)
    prim.attributes["TEXCOORD_0"] =
        b.addAccessor(texcoords, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, kArrayBuffer);
  if (!shaded.colors.empty())
    prim.attributes["COLOR_0"] =
        b.addAccessor(shaded.colors, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, kArrayBuffer);
  prim.indices = b.addAccessor(shaded.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                               kElementArrayBuffer);
  if (mesh.material >= 0) prim.material = mesh.material;

  tinygltf::Mesh out;
  out.name = mesh.name;
  out.primitives.push_back(std::move(prim));
  m.meshes.push_back(std::move(out));
}

// The scene's materials, as close as PBR gets to the seed's purely diffuse lighting.
void addMaterials(ModelBuilder& b, const Scene& scene) {
  tinygltf::Model& m = b.model();
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& src = scene.materials[i];
    tinygltf::Material mat;
    mat.name = "material " + std::to_string(i);
    const glm::vec4 f = src.baseColorFactor;
    mat.pbrMetallicRoughness.baseColorFactor = {shortest(f.x), shortest(f.y), shortest(f.z), shortest(f.w)};
    // The seed's lighting is purely diffuse: no metal, fully rough, so PBR viewers come close.
    mat.pbrMetallicRoughness.metallicFactor = 0.0;
    mat.pbrMetallicRoughness.roughnessFactor = 1.0;
    mat.doubleSided = src.doubleSided;
    if (f.w < 1.0f) mat.alphaMode = "BLEND";
    if (src.baseColorTexture >= 0)
      mat.pbrMetallicRoughness.baseColorTexture.index = b.texture(scene, src.baseColorTexture);
    m.materials.push_back(std::move(mat));
  }
}

// The light as a KHR_lights_punctual directional light on a node of its own (its -Z along the
// direction); returns that node's index.
int addLight(tinygltf::Model& m, const Settings& settings, const glm::dvec3& direction) {
  tinygltf::Light light;
  light.name = "LightLab directional light";
  light.type = "directional";
  light.color = color3(settings.light.color);
  light.intensity = diffuseToLux(settings.light.diffuseIntensity);
  // LightLab's own values, each float's shortest decimal form, so reading them back is exact.
  const DirectionalLight& l = settings.light;
  tinygltf::Value::Object exact;
  exact["direction"] = toValue(nlohmann::json(color3(l.direction)));  // as set, not normalized
  exact["color"] = toValue(nlohmann::json(color3(l.color)));
  exact["ambientIntensity"] = tinygltf::Value(shortest(l.ambientIntensity));
  exact["diffuseIntensity"] = tinygltf::Value(shortest(l.diffuseIntensity));
  tinygltf::Value::Object extras;
  extras["ambientIntensity"] = tinygltf::Value(shortest(settings.light.ambientIntensity));
  extras["lightlabLight"] = tinygltf::Value(std::move(exact));
  extras["lightlab"] = toValue(nlohmann::json::parse(settingsToJson(settings)));
  light.extras = tinygltf::Value(std::move(extras));
  m.lights.push_back(std::move(light));

  tinygltf::Node lightNode;
  lightNode.name = "LightLab light";
  lightNode.rotation = rotationFromMinusZ(direction);
  tinygltf::Value::Object lightRef;
  lightRef["light"] = tinygltf::Value(0);
  lightNode.extensions["KHR_lights_punctual"] = tinygltf::Value(std::move(lightRef));
  m.nodes.push_back(std::move(lightNode));
  return int(m.nodes.size() - 1);
}

}  // namespace

void exportGltf(const std::string& path, const Scene& scene, const Settings& settings) {
  const std::string ext = lowerExtension(path);
  if (ext != ".gltf" && ext != ".glb") throw Error(path, "the file name must end in .gltf or .glb");
  // In double: a float length rounds (1e-4, 0, 1) to exactly +Z and skews near-+Z rotations.
  const glm::dvec3 dir(settings.light.direction);
  const double len = glm::length(dir);
  if (!(std::isfinite(len) && len > 0.0))
    throw Error(path, "light direction must be a non-zero finite vector");

  ModelBuilder b(path);
  tinygltf::Model& m = b.model();

  addMaterials(b, scene);

  // Meshes with no triangles have no valid glTF form (accessor count must be >= 1); skip them and
  // their instances.
  std::vector<int> meshIndex(scene.meshes.size(), -1);
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
    const Mesh& mesh = scene.meshes[i];
    if (mesh.indices.empty() || mesh.positions.empty()) continue;
    if (mesh.material >= int(scene.materials.size()))
      throw Error(path, "mesh " + std::to_string(i) + " refers to missing material");
    addMesh(b, mesh, settings);
    meshIndex[i] = int(m.meshes.size() - 1);
  }

  tinygltf::Scene root;
  for (const MeshInstance& inst : scene.instances) {
    if (inst.mesh < 0 || std::size_t(inst.mesh) >= scene.meshes.size())
      throw Error(path, "instance refers to missing mesh " + std::to_string(inst.mesh));
    if (meshIndex[std::size_t(inst.mesh)] < 0) continue;
    tinygltf::Node node;
    node.mesh = meshIndex[std::size_t(inst.mesh)];
    if (!isIdentity(inst.world)) {
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) node.matrix.push_back(inst.world[c][r]);  // both column-major
    }
    m.nodes.push_back(std::move(node));
    root.nodes.push_back(int(m.nodes.size() - 1));
  }

  root.nodes.push_back(addLight(m, settings, dir / len));
  root.name = "LightLab scene";
  m.scenes.push_back(std::move(root));
  m.defaultScene = 0;
  m.extensionsUsed.push_back("KHR_lights_punctual");
  if (m.buffers[0].data.empty()) m.buffers.clear();  // a scene of only the light has no buffer

  // Through a stream: tinygltf's file writer does not report failed writes.
  const bool binary = ext == ".glb";
  std::ostringstream text;
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&m, text, /*prettyPrint=*/true, binary))
    throw Error(path, "cannot serialize the glTF model");
  const std::string bytes = text.str();
  writeFileAtomically(path, bytes);
}

}  // namespace lightlab

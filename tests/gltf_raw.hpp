#pragma once
// A glTF file read by hand, apart from the loader and tinygltf, so tests can compute what the loader
// should produce from the file's own data: the JSON, data-URI buffers, float accessors, node matrices.
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace lightlab::test {

/// The JSON of a .gltf file and its buffers (embedded as base64 data URIs).
struct RawGltf {
  nlohmann::json json;
  std::vector<std::vector<std::uint8_t>> buffers;

  explicit RawGltf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    json = nlohmann::json::parse(text.str());
    for (const auto& b : json.at("buffers")) {
      const std::string uri = b.at("uri");
      const auto comma = uri.find(";base64,");
      if (comma == std::string::npos) throw std::runtime_error("only data URIs are read here");
      buffers.push_back(base64(uri.substr(comma + 8)));
    }
  }

  static std::vector<std::uint8_t> base64(const std::string& s) {
    std::vector<std::uint8_t> out;
    std::uint32_t bits = 0;
    int count = 0;
    for (char c : s) {
      int v = -1;
      if (c >= 'A' && c <= 'Z') v = c - 'A';
      if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
      if (c >= '0' && c <= '9') v = c - '0' + 52;
      if (c == '+') v = 62;
      if (c == '/') v = 63;
      if (v < 0) continue;  // '=' padding
      bits = (bits << 6) | std::uint32_t(v);
      if ((count += 6) >= 8) {
        count -= 8;
        out.push_back(std::uint8_t(bits >> count));
      }
    }
    return out;
  }

  /// Accessor `index`'s elements as N floats each, from FLOAT or UNSIGNED_SHORT components (not
  /// normalized), honouring byteOffset and byteStride.
  template <int N>
  std::vector<std::array<double, N>> accessor(int index) const {
    const auto& a = json.at("accessors").at(std::size_t(index));
    const auto& v = json.at("bufferViews").at(a.at("bufferView").get<std::size_t>());
    const std::vector<std::uint8_t>& b = buffers.at(v.at("buffer").get<std::size_t>());
    const int type = a.at("componentType");
    const std::size_t size = type == 5126 ? 4 : 2;
    const std::size_t stride = v.value("byteStride", std::size_t(N) * size);
    const std::size_t start = v.value("byteOffset", std::size_t(0)) + a.value("byteOffset", std::size_t(0));
    std::vector<std::array<double, N>> out(a.at("count").get<std::size_t>());
    for (std::size_t e = 0; e < out.size(); ++e)
      for (int c = 0; c < N; ++c) {
        const std::uint8_t* p = &b.at(start + e * stride + std::size_t(c) * size);
        if (type == 5126) {
          float f;
          std::memcpy(&f, p, 4);
          out[e][std::size_t(c)] = f;
        } else {
          std::uint16_t u;
          std::memcpy(&u, p, 2);
          out[e][std::size_t(c)] = u;
        }
      }
    return out;
  }

  /// Node `index`'s local matrix: its `matrix`, or T * R * S from the quaternion formula.
  glm::dmat4 localMatrix(int index) const {
    const auto& n = json.at("nodes").at(std::size_t(index));
    glm::dmat4 m(1.0);
    if (n.contains("matrix")) {
      for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = n["matrix"][std::size_t(i)];
      return m;
    }
    const std::vector<double> t = n.value("translation", std::vector<double>{0, 0, 0});
    const std::vector<double> q = n.value("rotation", std::vector<double>{0, 0, 0, 1});
    const std::vector<double> s = n.value("scale", std::vector<double>{1, 1, 1});
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) m[col][row] = r[row][col] * s[std::size_t(col)];
    m[3] = glm::dvec4(t[0], t[1], t[2], 1.0);
    return m;
  }

  /// Every node's world matrix, walking the default scene from its roots.
  std::vector<glm::dmat4> worldMatrices() const {
    std::vector<glm::dmat4> world(json.at("nodes").size(), glm::dmat4(1.0));
    const auto& scene = json.at("scenes").at(json.value("scene", std::size_t(0)));
    for (int root : scene.at("nodes")) walk(root, glm::dmat4(1.0), world);
    return world;
  }

 private:
  void walk(int node, const glm::dmat4& parent, std::vector<glm::dmat4>& world) const {
    world[std::size_t(node)] = parent * localMatrix(node);
    for (int child : json.at("nodes").at(std::size_t(node)).value("children", std::vector<int>{}))
      walk(child, world[std::size_t(node)], world);
  }
};

}  // namespace lightlab::test

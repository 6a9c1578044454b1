// libFuzzer target: bytes -> a model file -> loadScene (with the early shading prediction) -> every
// mesh's normals under each NormalMode and Weighting. Any input must load into a well-formed Scene or
// throw one Error naming the file on one line; anything else (a crash, a sanitizer report, another
// exception, a NaN normal) aborts.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "error.hpp"
#include "gltf_loader.hpp"
#include "normals.hpp"

namespace {

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "gltf_fuzz: %s\n", what.c_str());
  std::abort();
}

// The loader reads files, and relative URIs resolve beside them: a private, empty folder keeps every
// input to its own bytes.
const std::string& modelPath() {
  static const std::string path = [] {
    char dir[] = "/tmp/lightlab_fuzz_XXXXXX";
    if (!mkdtemp(dir)) die("cannot create a temporary folder");
    return std::string(dir) + "/model.gltf";  // a GLB is recognised by its magic
  }();
  return path;
}

void checkScene(const lightlab::Scene& scene) {
  using namespace lightlab;
  for (const MeshInstance& instance : scene.instances)
    if (instance.mesh < 0 || std::size_t(instance.mesh) >= scene.meshes.size()) die("instance of no mesh");
  for (const Mesh& mesh : scene.meshes) {
    if (mesh.indices.size() % 3 != 0) die("index count not a multiple of 3");
    for (std::uint32_t i : mesh.indices)
      if (i >= mesh.positions.size()) die("index past the vertices");
    const std::size_t n = mesh.positions.size();
    if ((!mesh.normals.empty() && mesh.normals.size() != n) ||
        (!mesh.texcoords.empty() && mesh.texcoords.size() != n) ||
        (!mesh.colors.empty() && mesh.colors.size() != n))
      die("an attribute's length differs from the positions'");
    for (const glm::vec3& p : mesh.positions)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) die("non-finite position");
    for (NormalMode mode : {NormalMode::File, NormalMode::Face, NormalMode::Vertex}) {
      for (Weighting weighting : {Weighting::Uniform, Weighting::Area, Weighting::Angle, Weighting::Max}) {
        if (mode == NormalMode::Face && weighting != Weighting::Uniform) continue;  // flat: no weighting
        NormalSettings settings;
        settings.mode = mode;
        settings.weighting = weighting;
        // Welding and the crease split take their own paths; one weighting each keeps a run fast.
        settings.weld = weighting == Weighting::Angle;
        settings.creaseDeg = weighting == Weighting::Max ? 30.0f : 180.0f;
        const ShadedMesh shaded = buildShadedMesh(mesh, settings);
        for (const Vertex& v : shaded.vertices) {
          const glm::vec3& n = v.m_normal;
          if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) die("non-finite normal");
        }
      }
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = modelPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) die("cannot write " + path);
  }
  lightlab::LoadOptions options;
  options.onParsed = [](const std::vector<lightlab::ShadingNeeds>&) {};
  try {
    checkScene(lightlab::loadScene(path, options));
  } catch (const lightlab::Error& e) {
    const std::string message = e.what();
    if (message.rfind(path + ": ", 0) != 0) die("error not naming the file: " + message);
    if (message.find('\n') != std::string::npos) die("error on more than one line: " + message);
  }
  return 0;
}

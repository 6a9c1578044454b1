#pragma once
// The renderer's state (private to renderer*.cpp): its GPU meshes, programs, cached targets and the
// overlays' caches, shared by renderer.cpp (the scene and its relighting) and renderer_overlays.cpp
// (the normal arrows and the wireframe drawn over it).
#include <memory>
#include <unordered_map>
#include <vector>

#include "lightlab/lightlab_shaders.hpp"
#include "relight.hpp"
#include "renderer.hpp"
#include "renderer_gpu.hpp"
#include "shader_program.hpp"
#include "timing.hpp"

namespace lightlab {
namespace detail {

constexpr glm::vec3 kWireframeColor{0.1f, 0.8f, 1.0f};

struct ArrowKey {
  bool valid = false;
  float length = 0.0f;  // the setting: 0 is automatic
  int maxArrows = 0;
  NormalMatrixMode normalMatrix = NormalMatrixMode::InverseTranspose;
  NormalSettings normals;
  bool operator==(const ArrowKey& o) const {
    return valid == o.valid && length == o.length && maxArrows == o.maxArrows &&
           normalMatrix == o.normalMatrix && normals == o.normals;
  }
};

// What the arrows' screen-facing triangles were last built for.
struct ArrowView {
  glm::mat4 viewProj{0.0f};
  glm::vec4 viewport{0.0f};
  float widthPx = 0.0f;
  bool heads = false, lines = false;
  bool operator==(const ArrowView& o) const {
    return viewProj == o.viewProj && viewport == o.viewport && widthPx == o.widthPx && heads == o.heads &&
           lines == o.lines;
  }
};

}  // namespace detail

struct Renderer::Impl {
  using ArrowKey = detail::ArrowKey;
  using ArrowView = detail::ArrowView;
  using GpuMesh = detail::GpuMesh;
  using GpuTexture = detail::GpuTexture;
  using LightingProgram = detail::LightingProgram;
  using Variant = detail::Variant;
  std::vector<GpuMesh> meshes;
  std::vector<GpuTexture> textures;
  std::unordered_map<unsigned, LightingProgram> programs;
  std::unique_ptr<ShaderProgram> lines;
  gl::VertexArray arrowVao;
  gl::Buffer arrowBuffer;
  GLsizei arrowVertices = 0;
  ArrowKey arrowKey;
  RenderCounters counters;
  RelightTargets targets;
  std::unique_ptr<RelightPass> relight;
  TargetsContent cached;    // what the targets hold
  bool relitFaces = false;  // the last relight shaded with the face normals
  // The scene pass's viewport and clip map of the last draw, for the overlays and sampleSurface.
  glm::ivec4 viewport{0};
  glm::mat4 toWindow{1.0f};
  std::vector<NormalArrow> arrows;  // world space, rebuilt when arrowKey changes
  ArrowView arrowView;              // the uploaded triangles (or lines) are for this view

  LightingProgram& program(const Variant& v, RenderStats& stats) {
    LightingProgram& slot = programs[v.key()];
    if (!slot.program) {
      ++stats.programsBuilt;
      ++counters.shaderCompiles;
      buildLightingProgram(slot, v);
    }
    return slot;
  }

  RelightPass& relightPass() {
    if (!relight) relight = std::make_unique<RelightPass>();
    return *relight;
  }

  ShaderProgram& linesProgram() {
    if (!lines) {
      ++counters.shaderCompiles;
      lines = std::make_unique<ShaderProgram>(std::vector<std::string_view>{embedded::k_lines_vert},
                                              std::vector<std::string_view>{embedded::k_lines_frag}, "");
    }
    return *lines;
  }
};

}  // namespace lightlab

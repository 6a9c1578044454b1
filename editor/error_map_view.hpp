#pragma once
// The error map view: per pixel, the angle between the shading normal in use and the reference normal
// (or the methods' disagreement), drawn into a float target of its own, coloured on the CPU and shown
// over the viewport as a texture. Recomputed only when the scene, normals, camera or size change.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "camera.hpp"
#include "error_map.hpp"
#include "renderer.hpp"

namespace lightlab {

/// The view's GL resources and its last picture. Needs the editor's GL context current.
class ErrorMapView {
 public:
  ErrorMapView();
  ~ErrorMapView();
  ErrorMapView(const ErrorMapView&) = delete;
  ErrorMapView& operator=(const ErrorMapView&) = delete;

  /// Brings the picture up to date for `scene` (the document's `generation` of it, which the meshes are
  /// keyed on) as `renderer` shades it under `settings`, seen by `camera` at size pixels. Leaves the
  /// window bound, at viewport (0, 0, size).
  void update(const Scene& scene, std::uint64_t generation, Renderer& renderer, const Settings& settings,
              const CameraMatrices& camera, glm::ivec2 size);
  unsigned texture() const;  ///< RGBA8, rows bottom-up as GL stores them
  float scaleDeg() const { return m_scale; }
  float p99Deg() const { return m_p99; }
  ErrorMapMeasure measure() const { return m_measure; }

 private:
  struct Gl;
  void buildMeshes(const Scene& scene, Renderer& renderer, const NormalSettings& normals);
  void render(const Scene& scene, const Settings& settings, const CameraMatrices& camera, glm::ivec2 size);

  std::unique_ptr<Gl> m_gl;
  std::uint64_t m_generation = 0;
  NormalSettings m_normals;
  NormalMatrixMode m_normalMatrix = NormalMatrixMode::InverseTranspose;
  CameraSettings m_camera;
  glm::ivec2 m_size{0};
  bool m_valid = false;
  float m_scale = 1.0f, m_p99 = 0.0f;
  ErrorMapMeasure m_measure = ErrorMapMeasure::Exact;
};

}  // namespace lightlab

#pragma once
// Helpers for the headless render tests: one OSMesa context per test binary, render-and-read.
#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "headless_context.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"

namespace lightlab::test {

/// The process's headless context, made current on first use.
inline void ensureContext() {
  static std::unique_ptr<HeadlessContext> context = std::make_unique<HeadlessContext>();
}

/// Top-down RGBA8 pixels of `scene` drawn under `settings` at its output size.
inline std::vector<std::uint8_t> render(const Scene& scene, const Settings& settings) {
  ensureContext();
  Renderer renderer;
  renderer.setScene(&scene);
  OffscreenTarget target(settings.output.width, settings.output.height, settings.output.msaa);
  target.bind();
  renderer.draw(settings, target.width(), target.height());
  return target.readRgba();
}

/// The RGB of pixel (x, y) of a top-down image of width `w`, as 0..255 values.
inline glm::ivec3 pixel(const std::vector<std::uint8_t>& rgba, int w, int x, int y) {
  const std::size_t i = (std::size_t(y) * w + x) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2]};
}

}  // namespace lightlab::test

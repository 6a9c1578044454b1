#include "viewport_pane.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "annotate.hpp"
#include "arcball.hpp"
#include "editor_window.hpp"
#include "gizmo.hpp"
#include "gl.hpp"
#include "offscreen.hpp"
#include "png_io.hpp"
#include "probe_panel.hpp"
#include "render_target.hpp"
#include "split_pane.hpp"
#include "ui_map.hpp"

namespace lightlab {

namespace fs = std::filesystem;

ViewportPane::ViewportPane(EditorContext& context) : m_ctx(context) {
  m_renderer = std::make_unique<Renderer>();
  m_glRenderer = Renderer::glRendererName();
  m_maxShotSize = OffscreenTarget::maxSize();
  glGetIntegerv(GL_MAX_SAMPLES, &m_maxSamples);
}

RenderCounters ViewportPane::renderCounters() const {
  const RenderCounters& c = m_renderer->stats().counters;
  RenderCounters sum = m_retiredCounters;
  sum.rasterizations += c.rasterizations;
  sum.relightPasses += c.relightPasses;
  sum.normalRecomputes += c.normalRecomputes;
  sum.uploads += c.uploads;
  sum.shaderCompiles += c.shaderCompiles;
  sum.frames += c.frames;
  return sum;
}

// As lightlab-render does: the shaders the file calls for are compiled (and drawn once, where llvmpipe
// makes machine code) on this thread while the worker still validates and converts, by a renderer of
// its own, since preparing one drops its scene and the current one stays on screen meanwhile. The
// straight draw of the first picture is what it warms (drawNextDirect); the relit one that follows
// builds its own targets and programs.
void ViewportPane::onLoad(LoadNews& news) {
  if (news.ended) m_nextRenderer.reset();
  if (news.hasNeeds) {
    try {
      const glm::ivec2 size = m_ctx.viewportPixels();
      // The stand-in's picture is thrown away: one pixel holds it (GL clips the viewport to it), while
      // the renderer's own targets are made at the viewport's size.
      OffscreenTarget scratch(1, 1, 0);
      const RenderTarget stretched{scratch.renderTarget().framebuffer, size.x, size.y};
      const gl::ScopedTarget bound(stretched, windowTarget());
      if (!m_nextRenderer) m_nextRenderer = std::make_unique<Renderer>();
      m_nextRenderer->drawNextDirect();  // as the adopted scene will ask
      m_nextRenderer->prepare(m_ctx.doc.toDraw(), news.needs, stretched);
    } catch (const std::exception& e) {
      m_nextRenderer.reset();  // the first draw builds them instead
      std::cerr << "lightlab: warning: shaders not prepared: " << e.what() << "\n";
    }
  }
  if (news.adopted) m_streams = std::move(news.streams);
  syncScene();
}

// A scene the renderer does not hold yet (by the document's generation, whoever adopted it).
void ViewportPane::syncScene() {
  if (m_generation == m_ctx.doc.generation()) return;
  m_generation = m_ctx.doc.generation();
  if (m_nextRenderer) {
    m_retiredCounters = renderCounters();
    m_renderer = std::move(m_nextRenderer);
  }
  // Uploaded by the next draw, on this (GL) thread; the picture first, its relight targets the frame after.
  m_renderer->setScene(m_ctx.doc.scene(), std::move(m_streams));
  m_streams = {};
  m_renderer->drawNextDirect();
  m_hit = {};
  m_probe = {};
  m_pins.clear();  // they were points of the old scene
  m_timeFirstPicture = true;
}

void ViewportPane::afterPresent() {
  ++m_counters.frames;
  if (!m_sceneDrawn) ++m_counters.uiOnlyFrames;
  if (m_sceneDrawn && m_timeFirstPicture) {
    m_timeFirstPicture = false;
    const double ms = m_ctx.doc.secondsSinceLoadStart() * 1000.0;
    const RenderStats& st = m_renderer->stats();
    char text[200];
    std::snprintf(
        text, sizeof text,
        "lightlab: first picture %.1f ms after the load started (loader %.1f ms; its frame: normals "
        "%.1f, upload %.1f, draw %.1f ms)",
        ms, m_ctx.doc.loadSeconds() * 1000.0, st.normalsMs, st.uploadMs, st.drawMs);
    std::cerr << text << "\n";
    m_firstPictureMs = ms;
  }
  if (m_firstPictureMs >= 0.0) UiMap::value("firstPictureMs", std::to_string(m_firstPictureMs));
}

ShadedMeshSource ViewportPane::shadedSource() {
  return [this](int mesh) -> const ShadedMesh& {
    return m_renderer->shadedMesh(mesh, m_ctx.doc.settings().normals);
  };
}

// The scene is drawn only when what the picture depends on changed (ViewportView); every frame shows
// the last image, and ImGui draws over it.
void ViewportPane::draw(SplitPane& split) {
  syncScene();
  const glm::ivec2 size = m_ctx.viewportPixels();
  const Settings s = m_ctx.doc.toDraw();
  const int samples = outputSamples(s.output, m_maxSamples);
  m_sceneDrawn = false;
  try {
    if (split.active() && m_ctx.doc.scene()) {
      // Both sides draw through the renderers into the split view's own targets, replacing the cached
      // targets the single view's image was drawn with (the view notices by itself).
      m_sceneDrawn = split.draw(*m_renderer, s, size, m_maxSamples);
      if (m_sceneDrawn) ++m_counters.sceneDraws;
      return;
    }
    split.release();
    m_sceneDrawn = m_view.update(*m_renderer, s, size, samples, m_generation);
    if (m_sceneDrawn && m_renderer->targetsPending()) {
      m_view.invalidate();  // drawn straight: the next frame makes the relight targets
      m_ctx.window.requestFrames(1);
    }
    if (m_sceneDrawn) {
      ++m_counters.sceneDraws;
      if (m_renderer->stats().normalsRecomputed) {
        m_normalsMs = m_renderer->stats().normalsMs;
        reportFallbackNormals(m_renderer->stats().fallbackNormals);
      }
    }
  } catch (const std::exception& e) {
    m_ctx.say(e.what(), true);
  }
  if (m_view.msaaError() != m_msaaReported) {
    m_msaaReported = m_view.msaaError();
    if (!m_msaaReported.empty()) m_ctx.say(m_msaaReported, true);
  }
  m_view.present(m_ctx.window.framebufferSize());
}

void ViewportPane::reportFallbackNormals(std::size_t count) {
  if (count == m_fallbackNormals) return;
  m_fallbackNormals = count;
  if (count == 0) return;
  const std::string text =
      std::to_string(count) +
      " vertices have only degenerate triangles around them: drawn with the +Z fallback normal "
      "(float positions far from the origin lose their shape)";
  std::cerr << "lightlab: warning: " << text << "\n";
  m_ctx.say(m_ctx.message.text.empty() ? text : m_ctx.message.text + "\n" + text, false);
}

SurfaceHit ViewportPane::pickAt(glm::vec2 mouse, bool needTriangle) {
  const Scene& scene = *m_ctx.doc.scene();
  const CameraMatrices cam = m_ctx.camera();
  const ViewportRect rect = m_ctx.layout.rect();
  const glm::vec2 local = mouse - rect.origin;
  const Ray ray = pixelRay(cam.view, cam.proj, local + glm::vec2(0.5f), rect.size);
  // The image answers only for the camera it was drawn with; a drag earlier in this frame moved it.
  if (m_view.current(*m_renderer, m_ctx.doc.toDraw())) {
    const glm::vec2 scale = m_ctx.window.pixelScale();
    const ViewportSample sample = m_view.sample(*m_renderer, glm::ivec2(glm::floor(local * scale)));
    if (sample.kind == ViewportSample::Background) return {};
    const bool located = sample.kind == ViewportSample::Surface || sample.kind == ViewportSample::Depth;
    if (located && !needTriangle) {
      SurfaceHit hit;
      hit.hit = true;
      hit.position = sample.surface.position;
      hit.distance = glm::dot(sample.surface.position - ray.origin, ray.direction);
      return hit;
    }
    // The probe needs the triangle (its texture coordinates, colours and corners): the ray is tested
    // against the triangles around the image's point only.
    if (located) {
      const SurfaceHit hit = m_locator.locate(ray, sample.surface.position, scene, shadedSource());
      if (hit.hit) return hit;
    }
  }
  // A multisampled image without cached targets, a camera that moved since the image, or a point the
  // grid does not place (an arrow's pixel): the full cast.
  return pickSurface(ray, scene, shadedSource());
}

ProbeSample ViewportPane::probeAt(const SurfaceHit& hit) {
  const Scene* scene = m_ctx.doc.scene();
  if (!scene || !hit.hit || hit.instance < 0 || std::size_t(hit.instance) >= scene->instances.size())
    return {};
  const Settings& s = m_ctx.doc.settings();
  return probeSurface(hit, *scene, m_renderer->shadedMesh(scene->instances[hit.instance].mesh, s.normals), s);
}

void ViewportPane::updateProbe(bool probeShown) {
  if (!probeShown || !m_ctx.doc.scene() || m_ctx.input.dragging()) return;
  const glm::vec2 mouse = m_ctx.input.mouse();
  const bool over = m_ctx.layout.rect().contains(mouse) && !ImGui::GetIO().WantCaptureMouse;
  if (!over) {
    m_hit = {};
    m_probe = {};
    return;
  }
  // Cast only when what decides the hit changed; the light alone only re-evaluates the shading.
  const Settings s = m_ctx.doc.current();
  ProbeCache& c = m_probeCache;
  const bool newSurface = s.normals != c.normals || c.generation != m_ctx.doc.generation();
  if (mouse != c.mouse || !(s.camera == c.camera) || newSurface) {
    if (newSurface) m_locator.reset();
    m_hit = pickAt(mouse, true);
    c = {mouse, s.camera, s.normals, m_ctx.doc.generation()};
  }
  m_pins.update([this](const SurfaceHit& hit) { return probeAt(hit); });
  m_probe = m_hit.hit ? probeAt(m_hit) : ProbeSample{};
}

// Shift+click on the model while the probe is shown pins the point under the mouse.
bool ViewportPane::pinClick(const InputEvent& e, bool probeShown) {
  const Scene* scene = m_ctx.doc.scene();
  if (e.kind != InputEvent::Button || e.action != InputAction::Press || e.button != kMouseLeft ||
      !(e.mods & kModShift) || (e.mods & kModCtrl) || !probeShown || !scene ||
      ImGui::GetIO().WantCaptureMouse)
    return false;
  const glm::vec2 mouse(float(e.x), float(e.y));
  const ViewportRect rect = m_ctx.layout.rect();
  if (!rect.contains(mouse)) return false;
  const CameraMatrices cam = m_ctx.camera();
  // On the sun, Shift+drag turns the light in 15-degree steps, as without the probe.
  const GizmoLayout layout = layoutGizmo(cam.view, cam.proj, rect.origin, rect.size, scene->bounds,
                                         m_ctx.doc.settings().light.direction);
  if (m_ctx.input.gizmo().overHandle(layout, mouse)) return false;
  const Ray ray = pixelRay(cam.view, cam.proj, mouse - rect.origin + glm::vec2(0.5f), rect.size);
  const SurfaceHit hit = pickSurface(ray, *scene, shadedSource());
  if (!hit.hit) return true;  // a pin click on the background does nothing, and does not orbit
  const int number = m_pins.add(hit, probeAt(hit));
  if (number == 0) m_ctx.say("Eight probes are pinned: remove one in the probe window to pin another", false);
  m_ctx.window.requestFrames(2);
  return true;
}

// The gizmo over the scene (and the probe's ring), under every window.
void ViewportPane::overlay(bool probeShown, bool sideBySide, float azimuthHintDeg) {
  // Side by side, the halves have cameras of their own: the gizmo would point at neither.
  const Scene* scene = m_ctx.doc.scene();
  if (!scene || sideBySide) return;
  const CameraMatrices cam = m_ctx.camera();
  const ViewportRect rect = m_ctx.layout.rect();
  const glm::vec3 direction = m_ctx.doc.settings().light.direction;
  const GizmoLayout layout =
      layoutGizmo(cam.view, cam.proj, rect.origin, rect.size, scene->bounds, direction);
  const LightGizmo& gizmo = m_ctx.input.gizmo();
  const bool hot = !m_ctx.input.dragging() && !ImGui::GetIO().WantCaptureMouse &&
                   gizmo.overHandle(layout, m_ctx.input.mouse());
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  gizmo.draw(dl, layout, hot);
  if (gizmo.dragging()) {
    const AzimuthElevation a = toAzimuthElevation(direction, azimuthHintDeg);
    char buf[64];
    std::snprintf(buf, sizeof buf, "from az %.0f  el %.0f", a.azimuthDeg, a.elevationDeg);
    dl->AddText(ImVec2(layout.handle.x + 16.0f, layout.handle.y - 20.0f), IM_COL32(255, 240, 200, 255), buf);
  }
  drawPinMarks(dl, pinMarks(m_pins, cam.view, cam.proj, rect.size), rect.origin);
  if (probeShown && m_probe.valid) {
    const ImVec2 m(m_ctx.input.mouse().x, m_ctx.input.mouse().y);
    dl->AddCircle(m, 6.0f, IM_COL32(255, 255, 255, 200), 16, 1.5f);
    dl->AddCircle(m, 7.5f, IM_COL32(0, 0, 0, 160), 16, 1.0f);
  }
}

void ViewportPane::probeWindowFrame(bool* probeShown) {
  const ProbeWindowAction action = probeWindow(probeShown, m_probe, m_ctx.doc.settings(), m_pins,
                                               {12.0f, m_ctx.layout.menuHeight + 12.0f});
  if (action.removePin) m_pins.remove(action.removePin);
  if (action.clearPins) m_pins.clear();
}

void ViewportPane::annotateShot(std::vector<std::uint8_t>& pixels, int width, int height, const Settings& s) {
  const Scene* scene = m_ctx.doc.scene();
  if (!scene || m_pins.pins().empty()) return;
  const CameraMatrices cam =
      cameraMatrices(s.camera, scene->bounds, float(width) / float(std::max(height, 1)));
  // A shot larger than the viewport gets its marks larger too, so they read the same.
  const int scale =
      std::max(1, int(std::lround(float(height) / float(std::max(1, m_ctx.viewportPixels().y)))));
  annotateImage(pixels, width, height, pinMarks(m_pins, cam.view, cam.proj, glm::vec2(width, height)),
                pinLegendLines(m_pins), scale);
}

void ViewportPane::takeScreenshot(SplitPane& split) {
  const Scene* scene = m_ctx.doc.scene();
  if (!scene) return;
  try {
    Settings s = m_ctx.doc.current();
    const glm::ivec2 size =
        m_shot.viewportSize ? m_ctx.viewportPixels() : glm::ivec2(m_shot.width, m_shot.height);
    s.output.width = std::clamp(size.x, 1, m_maxShotSize);
    s.output.height = std::clamp(size.y, 1, m_maxShotSize);
    if (m_shot.arrows == 1) s.arrows.show = false;
    if (m_shot.arrows == 2) s.arrows.show = true;
    s.output.background.a = m_shot.transparent ? 0.0f : 1.0f;
    fs::path path;
    if (m_shot.autoName) {
      const fs::path folder = m_shot.folder.empty() ? "." : m_shot.folder;
      std::error_code ec;
      fs::create_directories(folder, ec);
      path = nextScreenshotPath(folder, modelStem(scene->source));
    } else {
      path = m_shot.path;
    }
    std::vector<std::uint8_t> pixels;
    if (split.active()) {
      pixels = split.screenshot(*m_renderer, s, m_maxSamples);  // the split view as shown
    } else {
      OffscreenTarget target(s.output.width, s.output.height, s.output.msaa);
      const gl::ScopedTarget bound(target.renderTarget(), windowTarget());
      m_renderer->draw(s, target.renderTarget());
      pixels = target.readRgba();
    }
    if (s.output.background.a < 1.0f) unpremultiplyAlpha(pixels);
    if (m_shot.annotated) annotateShot(pixels, s.output.width, s.output.height, s);
    writePng(path.string(), s.output.width, s.output.height, pixels, settingsToJson(s),
             s.output.pngCompression);
    std::cout << "lightlab: wrote " << path.string() << "\n" << std::flush;
    m_ctx.say("Saved " + path.string() + " (" + std::to_string(s.output.width) + "x" +
                  std::to_string(s.output.height) + ")",
              false);
  } catch (const std::exception& e) {
    m_ctx.say(e.what(), true);
  }
}

RenderTarget ViewportPane::windowTarget() const {
  const glm::ivec2 window = m_ctx.window.framebufferSize();
  return RenderTarget::window(window.x, window.y);
}

}  // namespace lightlab

// The rendered accuracy measurements: per-vertex against per-fragment shading, and MSAA against a
// supersampled reference, each timed over whole frames.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "accuracy_detail.hpp"
#include "gl.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"

namespace lightlab::accuracy_detail {
namespace {

// Everything the measurement changes, put back on destruction (also when a measurement throws).
class GlStateGuard {
 public:
  GlStateGuard() {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &m_draw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &m_read);
    glGetIntegerv(GL_VIEWPORT, m_viewport);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, m_clear);
    glGetIntegerv(GL_CURRENT_PROGRAM, &m_program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &m_vao);
    glGetIntegerv(GL_PACK_ALIGNMENT, &m_pack);
    m_depthTest = glIsEnabled(GL_DEPTH_TEST);
    m_cull = glIsEnabled(GL_CULL_FACE);
  }
  ~GlStateGuard() {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(m_draw));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(m_read));
    glViewport(m_viewport[0], m_viewport[1], m_viewport[2], m_viewport[3]);
    glClearColor(m_clear[0], m_clear[1], m_clear[2], m_clear[3]);
    glUseProgram(GLuint(m_program));
    glBindVertexArray(GLuint(m_vao));
    glPixelStorei(GL_PACK_ALIGNMENT, m_pack);
    (m_depthTest ? glEnable : glDisable)(GL_DEPTH_TEST);
    (m_cull ? glEnable : glDisable)(GL_CULL_FACE);
  }
  GlStateGuard(const GlStateGuard&) = delete;
  GlStateGuard& operator=(const GlStateGuard&) = delete;

 private:
  GLint m_draw = 0, m_read = 0, m_viewport[4] = {0, 0, 0, 0}, m_program = 0, m_vao = 0, m_pack = 4;
  GLfloat m_clear[4] = {0, 0, 0, 0};
  GLboolean m_depthTest = GL_FALSE, m_cull = GL_FALSE;
};

// ---- renders --------------------------------------------------------------------------------------

// Reads the bound single-sample framebuffer's depth: 1 where something was drawn, rows top to bottom.
Mask coverageMask(int w, int h) {
  std::vector<float> depth(std::size_t(w) * h);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  Mask mask(depth.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      mask[std::size_t(h - 1 - y) * w + x] = depth[std::size_t(y) * w + x] < 1.0f ? 1 : 0;
  return mask;
}

// Grows a mask by one pixel, so the anti-aliased fringe just outside a silhouette counts too.
Mask dilate(const Mask& m, int w, int h) {
  Mask out(m.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool any = false;
      for (int dy = -1; dy <= 1 && !any; ++dy)
        for (int dx = -1; dx <= 1 && !any; ++dx) {
          const int xx = x + dx, yy = y + dy;
          any = xx >= 0 && yy >= 0 && xx < w && yy < h && m[std::size_t(yy) * w + xx];
        }
      out[std::size_t(y) * w + x] = any;
    }
  return out;
}

// Per pixel, the largest channel difference in 0..255, averaged and maximized over the mask.
ErrorStat pixelDifference(const Pixels& a, const Pixels& b, const Mask& mask) {
  ErrorStat e;
  double sum = 0.0;
  for (std::size_t p = 0; p < mask.size(); ++p) {
    if (!mask[p]) continue;
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[p * 4 + c]) - int(b[p * 4 + c])));
    sum += d;
    e.max = std::max(e.max, double(d));
    ++e.samples;
  }
  e.measured = e.samples > 0;
  e.mean = e.measured ? sum / double(e.samples) : 0.0;
  return e;
}

// Samples the bound draw framebuffer really has: drivers round requests (llvmpipe has only 4x).
int boundSamples() {
  GLint s = 0;
  glGetIntegerv(GL_SAMPLES, &s);
  return s;
}

struct Timed {
  Pixels pixels;
  double ms = 0.0;
};

// One warm-up frame (shader compile, upload), then `frames` timed ones; `withReadback` puts the
// resolve and readback inside the timing.
Timed timeFrames(Renderer& renderer, const Settings& s, const OffscreenTarget& target, int frames,
                 bool withReadback) {
  target.bind();
  renderer.draw(s, target.width(), target.height());
  glFinish();
  std::vector<double> times;
  Timed out;
  for (int i = 0; i < std::max(1, frames); ++i) {
    target.bind();
    const auto start = Clock::now();
    renderer.draw(s, target.width(), target.height());
    if (withReadback)
      out.pixels = target.readRgba();
    else
      glFinish();
    times.push_back(msSince(start));
  }
  if (!withReadback) out.pixels = target.readRgba();
  out.ms = median(times);
  return out;
}

void measureShading(Renderer& renderer, const Settings& base, const AccuracyOptions& options,
                    AccuracyReport& report) {
  AccuracyOptionReport r{
      AccuracyOption::Shading,
      "/255",
      "per-fragment shading (the seed's Phong shading): largest channel difference a pixel, "
      "over covered pixels, no MSAA",
      "one frame, glFinish'ed, median after a warm-up frame (no readback)",
      true,
      {}};
  OffscreenTarget target(options.width, options.height, 0);
  Settings s = base;
  s.output.msaa = 0;
  s.shading = Shading::Fragment;
  const Timed fragment = timeFrames(renderer, s, target, options.frames, false);
  // The target still holds the last fragment frame's depth.
  const Mask mask = coverageMask(target.width(), target.height());
  s.shading = Shading::Vertex;
  const Timed vertex = timeFrames(renderer, s, target, options.frames, false);

  AccuracyChoice f{"fragment", base.shading == Shading::Fragment, true, {}, fragment.ms, "", {}, 0.0, 0.0,
                   {}};
  f.error = pixelDifference(fragment.pixels, fragment.pixels, mask);
  AccuracyChoice v{"vertex", base.shading == Shading::Vertex, false, {}, vertex.ms, "", {}, 0.0, 0.0, {}};
  v.error = pixelDifference(vertex.pixels, fragment.pixels, mask);
  r.choices = {f, v};
  report.options.push_back(r);
}

// A render with at least 16 samples a pixel: 16x MSAA where the driver has it, otherwise the largest
// MSAA at 2x2 (or more) the size, box-filtered down.
Pixels referenceRender(Renderer& renderer, const Settings& s, int w, int h, std::string& what) {
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (maxSamples >= 16) {
    OffscreenTarget target(w, h, 16);
    target.bind();
    renderer.draw(s, w, h);
    what = "16x MSAA";
    return target.readRgba();
  }
  const int perPixel = std::max(1, int(maxSamples));
  int f = 1;
  while (f * f * perPixel < 16 && f < 4) ++f;
  const int limit = OffscreenTarget::maxSize();
  while (f > 1 && (w * f > limit || h * f > limit)) --f;
  OffscreenTarget target(w * f, h * f, perPixel);
  target.bind();
  renderer.draw(s, target.width(), target.height());
  const int actual = std::max(1, boundSamples());
  const Pixels big = target.readRgba();
  what = std::to_string(f) + "x" + std::to_string(f) + " supersampled " + std::to_string(actual) +
         "x MSAA (" + std::to_string(f * f * actual) + " samples a pixel)";
  if (f == 1) return big;
  Pixels out(std::size_t(w) * h * 4);
  const int bw = w * f;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (int dy = 0; dy < f; ++dy)
          for (int dx = 0; dx < f; ++dx) sum += big[(std::size_t(y * f + dy) * bw + (x * f + dx)) * 4 + c];
        out[(std::size_t(y) * w + x) * 4 + c] = std::uint8_t((sum + f * f / 2) / (f * f));
      }
  return out;
}

void measureMsaa(Renderer& renderer, const Settings& base, const AccuracyOptions& options,
                 AccuracyReport& report) {
  Settings s = base;
  const int w = options.width, h = options.height;
  std::string what;
  s.output.msaa = 16;
  const Pixels reference = referenceRender(renderer, s, w, h, what);
  AccuracyOptionReport r{AccuracyOption::Msaa,
                         "/255",
                         what +
                             ": largest channel difference a pixel, over covered pixels and one pixel "
                             "around them",
                         "one frame including the resolve and readback, median after a warm-up frame",
                         true,
                         {}};

  std::vector<int> choices = options.msaaChoices;
  const int current = base.output.msaa <= 1 ? 0 : base.output.msaa;
  if (std::find(choices.begin(), choices.end(), current) == choices.end()) choices.push_back(current);
  Mask mask;
  std::vector<Timed> results;
  std::vector<int> actual;
  for (int samples : choices) {
    OffscreenTarget target(w, h, samples);
    target.bind();
    actual.push_back(boundSamples());
    s.output.msaa = samples;
    results.push_back(timeFrames(renderer, s, target, options.frames, true));
    if (mask.empty() && samples <= 1) {  // the single-sample target still holds its depth
      target.bind();
      mask = dilate(coverageMask(w, h), w, h);
    }
  }
  if (mask.empty()) {  // no 0x choice asked for: take the coverage from a plain render
    OffscreenTarget target(w, h, 0);
    target.bind();
    s.output.msaa = 0;
    renderer.draw(s, w, h);
    mask = dilate(coverageMask(w, h), w, h);
  }
  for (std::size_t i = 0; i < choices.size(); ++i) {
    AccuracyChoice c;
    c.name = std::to_string(choices[i]);
    c.current = choices[i] == current;
    c.costMs = results[i].ms;
    c.error = pixelDifference(results[i].pixels, reference, mask);
    const int requested = choices[i] <= 1 ? 0 : choices[i];
    if (actual[i] != requested)
      c.note = actual[i] > 1 ? "runs as " + std::to_string(actual[i]) + "x" : "runs without MSAA";
    r.choices.push_back(c);
  }
  report.options.push_back(r);
}

}  // namespace

void measureRenders(const Scene& scene, const Settings& settings, const AccuracyOptions& options,
                    AccuracyReport& report) {
  const GlStateGuard guard;
  // A renderer of its own: the caller's caches and uploads stay as they were. Every frame drawn in
  // full (no relight): the cost measured is a frame's rasterisation.
  Renderer renderer(RendererOptions{false, false});
  renderer.setScene(&scene);
  Settings s = settings;
  s.arrows.show = false;  // the arrows are lines over the surface, not part of its shading
  s.output.background.a = 1.0f;
  measureShading(renderer, s, options, report);
  measureMsaa(renderer, s, options, report);
}

}  // namespace lightlab::accuracy_detail

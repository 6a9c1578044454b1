// The rendered accuracy measurements: per-vertex against per-fragment shading, and MSAA against a
// supersampled reference, each timed over whole frames.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "accuracy_detail.hpp"
#include "accuracy_exact.hpp"
#include "gl.hpp"
#include "offscreen.hpp"
#include "renderer.hpp"

namespace lightlab::accuracy_detail {
namespace {

// The state the renderer changes, apart from the target (which measureAccuracy binds again), put
// back on destruction (also when a measurement throws).
class GlStateGuard {
 public:
  GlStateGuard() {
    glGetFloatv(GL_COLOR_CLEAR_VALUE, m_clear);
    glGetIntegerv(GL_CURRENT_PROGRAM, &m_program);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &m_vao);
    glGetIntegerv(GL_PACK_ALIGNMENT, &m_pack);
    m_depthTest = glIsEnabled(GL_DEPTH_TEST);
    m_cull = glIsEnabled(GL_CULL_FACE);
  }
  ~GlStateGuard() {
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
  GLint m_program = 0, m_vao = 0, m_pack = 4;
  GLfloat m_clear[4] = {0, 0, 0, 0};
  GLboolean m_depthTest = GL_FALSE, m_cull = GL_FALSE;
};

// ---- renders --------------------------------------------------------------------------------------

// Reads a single-sample target's depth: 1 where something was drawn, rows top to bottom.
Mask coverageMask(const OffscreenTarget& target) {
  const int w = target.width(), h = target.height();
  std::vector<float> depth(std::size_t(w) * h);
  target.bind();
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  Mask mask(depth.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      mask[std::size_t(h - 1 - y) * w + x] = depth[std::size_t(y) * w + x] < 1.0f ? 1 : 0;
  return mask;
}

// Samples a target really has: drivers round requests (llvmpipe has only 4x).
int samplesOf(const OffscreenTarget& target) {
  target.bind();
  GLint s = 0;
  glGetIntegerv(GL_SAMPLES, &s);
  return s;
}

// A render with at least 16 samples a pixel: 16x MSAA where the driver has it, otherwise the largest
// MSAA at 2x2 (or more) the size, box-filtered down.
Pixels referenceRender(Renderer& renderer, const Settings& s, int w, int h, std::string& what) {
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (maxSamples >= 16) {
    OffscreenTarget target(w, h, 16);
    renderer.draw(s, target.renderTarget());
    what = "16x MSAA";
    return target.readRgba();
  }
  const int perPixel = std::max(1, int(maxSamples));
  int f = 1;
  while (f * f * perPixel < 16 && f < 4) ++f;
  const int limit = OffscreenTarget::maxSize();
  while (f > 1 && (w * f > limit || h * f > limit)) --f;
  OffscreenTarget target(w * f, h * f, perPixel);
  renderer.draw(s, target.renderTarget());
  const int actual = std::max(1, samplesOf(target));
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

// One frame to time: a choice's settings and the target it draws into.
struct Frame {
  std::string name;
  AccuracyOption option;
  Settings settings;
  int requested = 0, actual = 0;
  std::string note;
  std::unique_ptr<OffscreenTarget> target;
  Pixels pixels;
};

// The MSAA rows: one per sample count the driver really runs ("2x runs as 4x" is the 4x row), at the
// current shading; then the other shading at the current MSAA. No two share their settings.
std::vector<Frame> framesToTime(const Settings& base, const AccuracyOptions& options, int w, int h) {
  std::vector<int> choices = options.msaaChoices;
  const int current = outputSamples(base.output);
  if (std::find(choices.begin(), choices.end(), current) == choices.end()) choices.push_back(current);
  std::sort(choices.begin(), choices.end());
  std::vector<Frame> frames;
  std::vector<std::vector<int>> asked;  // per row, the requested counts it stands for
  int currentActual = 0;
  for (int samples : choices) {
    auto target = std::make_unique<OffscreenTarget>(w, h, samples);
    const int samplesRun = samplesOf(*target);
    const int actual = samplesRun <= 1 ? 0 : samplesRun;
    if (samples == current) currentActual = actual;
    auto same =
        std::find_if(frames.begin(), frames.end(), [&](const Frame& f) { return f.actual == actual; });
    if (same != frames.end()) {  // the same work as a row already there: one row for both
      asked[std::size_t(same - frames.begin())].push_back(samples);
      continue;
    }
    Frame f;
    f.name = std::to_string(actual);
    f.option = AccuracyOption::Msaa;
    f.settings = base;
    f.actual = actual;
    f.target = std::move(target);
    frames.push_back(std::move(f));
    asked.push_back({samples});
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    Frame& f = frames[i];
    const std::vector<int>& a = asked[i];
    // Clicking the row applies what runs, or the user's own request where it is one of them.
    const bool hasCurrent = std::find(a.begin(), a.end(), current) != a.end();
    f.requested = hasCurrent ? current : f.actual;
    f.settings.output.msaa = f.requested;
    std::string others;
    for (int r : a)
      if (r != f.actual) others += (others.empty() ? "" : " and ") + std::to_string(r) + "x";
    if (!others.empty())
      f.note = others +
               (a.size() > 2 || others.find(" and ") != std::string::npos ? " run as " : " runs as ") +
               (f.actual > 1 ? std::to_string(f.actual) + "x" : "no MSAA");
  }
  Frame other;
  other.option = AccuracyOption::Shading;
  other.settings = base;
  other.settings.shading = base.shading == Shading::Fragment ? Shading::Vertex : Shading::Fragment;
  other.name = toString(other.settings.shading);
  other.requested = current;
  other.actual = currentActual;
  other.target = std::make_unique<OffscreenTarget>(w, h, current);
  frames.push_back(std::move(other));
  return frames;
}

AccuracyChoice choiceOf(const Frame& f, const Settings& base, const Timing& t) {
  AccuracyChoice c;
  c.name = f.name;
  c.note = f.note;
  c.settings = f.settings;
  c.current =
      f.option == AccuracyOption::Msaa && outputSamples(f.settings.output) == outputSamples(base.output);
  c.costMs = t.median;
  c.costMinMs = t.min;
  c.costMaxMs = t.max;
  return c;
}

void measureFrames(Renderer& renderer, const Scene& scene, const Settings& base,
                   const AccuracyOptions& options, Progress& progress, AccuracyReport& report) {
  const int w = options.width, h = options.height;
  std::vector<Frame> frames = framesToTime(base, options, w, h);
  const std::vector<Timing> times = timeAlternating(
      frames.size(),
      [&](std::size_t i) {
        renderer.draw(frames[i].settings, frames[i].target->renderTarget());
        frames[i].pixels = frames[i].target->readRgba();  // the resolve and the readback, for every row
      },
      options.frames, options.budgetMs, progress);

  OffscreenTarget single(w, h, 0);
  Settings plain = base;
  plain.output.msaa = 0;
  renderer.draw(plain, single.renderTarget());
  const Mask covered = coverageMask(single);
  const Mask edges = edgeMask(covered, w, h, 1);
  std::string what;
  Settings ref = base;
  ref.output.msaa = 16;
  const Pixels reference = referenceRender(renderer, ref, w, h, what);
  const std::optional<ExactImage> exact = exactImage(scene, base, w, h);
  Mask exactEdges;
  if (exact) {  // the silhouette of the surface or of the mesh, a pixel either side
    exactEdges = edgeMask(exact->covered, w, h, 1);
    for (std::size_t p = 0; p < exactEdges.size(); ++p) exactEdges[p] = exactEdges[p] || edges[p];
  }
  const Pixels* currentPixels = nullptr;
  for (const Frame& f : frames)
    if (f.option == AccuracyOption::Msaa && f.settings.output.msaa == outputSamples(base.output))
      currentPixels = &f.pixels;
  if (!currentPixels) currentPixels = &frames.front().pixels;

  const std::string exactNote =
      exact ? "; pixel error: against the exact picture of the analytic surface (a ray a "
              "pixel, 16 at its silhouette)"
            : "";
  AccuracyOptionReport msaa{AccuracyOption::Msaa,
                            "/255",
                            what +
                                ": largest channel difference a pixel, over edge pixels only (the "
                                "silhouette, one pixel either side)" +
                                exactNote + (exactNote.empty() ? "" : ", over the same edges"),
                            "one frame with its resolve and readback, median of rounds alternating between "
                            "every MSAA and shading choice after a warm-up",
                            true,
                            {}};
  AccuracyOptionReport shading{
      AccuracyOption::Shading,
      "/255",
      std::string("the current ") + toString(base.shading) +
          " shading at the current MSAA (listed as that MSAA row): largest channel difference a pixel, "
          "over covered pixels" +
          exactNote +
          (exactNote.empty() ? "" : ", over pixels both cover, a pixel in from either silhouette"),
      msaa.cost,
      true,
      {}};
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    AccuracyChoice c = choiceOf(f, base, times[i]);
    if (f.option == AccuracyOption::Msaa) {
      if (exact) c.pixelError = pixelErrorStat(f.pixels, exact->rgba, exactEdges);
      c.error = pixelErrorStat(f.pixels, reference, edges);
      msaa.choices.push_back(c);
    } else {
      c.error = pixelErrorStat(f.pixels, *currentPixels, covered);
      if (exact)
        c.pixelError = pixelErrorStat(f.pixels, exact->rgba, interiorMask(exact->covered, covered, w, h, 1));
      c.reference = f.settings.shading == Shading::Fragment;
      shading.choices.push_back(c);
    }
  }
  report.options.push_back(shading);
  report.options.push_back(msaa);
}

}  // namespace

void measureRenders(const Scene& scene, const Settings& settings, const AccuracyOptions& options,
                    Progress& progress, AccuracyReport& report) {
  const GlStateGuard guard;
  // A renderer of its own: the caller's caches and uploads stay as they were. Every frame drawn in
  // full (no relight): the cost measured is a frame's rasterisation.
  Renderer renderer(RendererOptions{false, false});
  renderer.setScene(&scene);
  Settings s = settings;
  s.arrows.show = false;  // the arrows are lines over the surface, not part of its shading
  s.output.background.a = 1.0f;
  measureFrames(renderer, scene, s, options, progress, report);
}

}  // namespace lightlab::accuracy_detail

#include "accuracy_report.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <sstream>
#include <thread>

#include "accuracy.hpp"
#include "accuracy_exact.hpp"
#include "accuracy_report_svg.hpp"
#include "atomic_file.hpp"
#include "gl.hpp"
#include "lightlab_git_describe.hpp"
#include "normal_matrix.hpp"
#include "offscreen.hpp"
#include "reference_surfaces.hpp"
#include "renderer.hpp"
#include "timing.hpp"

namespace lightlab {
namespace {

namespace svg = report_svg;
const std::vector<Weighting> kWeightings = enumValues<Weighting>();  // the table's order

std::string fmt(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string firstLine(const std::string& path, const std::string& prefix) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (prefix.empty() || line.compare(0, prefix.size(), prefix) == 0) return line;
  return "";
}

// Everything the report says about where it ran.
struct Machine {
  std::string uname, cpu, gl, date, commit, loadStart, loadEnd;
  unsigned cores = 0;
};

Machine describeMachine() {
  Machine m;
  utsname u{};
  if (uname(&u) == 0) m.uname = std::string(u.sysname) + " " + u.release + " " + u.version + " " + u.machine;
  std::string cpu = firstLine("/proc/cpuinfo", "model name");
  m.cpu = cpu.empty() ? "unknown" : cpu.substr(cpu.find(':') + 2);
  m.cores = std::thread::hardware_concurrency();
  m.gl = Renderer::glRendererName();
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", &tm);
  m.date = buf;
  m.commit = LIGHTLAB_GIT_DESCRIBE;
  m.loadStart = firstLine("/proc/loadavg", "");
  return m;
}

// What the sections write: CSV rows, markdown, and the SVG files.
struct Out {
  std::ostringstream csv, md;
  std::vector<std::pair<std::string, std::string>> svgs;  // name, document
  const AccuracyReportOptions* options = nullptr;
  int step = 0, steps = 1;
  Clock::time_point start = Clock::now();
  void progress(const std::string& what) {
    ++step;
    if (!options->onProgress) return;
    const double s = secondsSince(start);
    options->onProgress("[" + std::to_string(step) + "/" + std::to_string(steps) + "] " + what + " (" +
                        fmt(s, 3) + " s)");
  }
  void row(const std::string& section, const std::string& surface, const std::string& tess, long triangles,
           const std::string& choice, const std::string& metric, double value, const std::string& unit) {
    csv << section << "," << surface << "," << tess << "," << triangles << "," << choice << "," << metric
        << "," << fmt(value, 6) << "," << unit << "\n";
  }
};

double meanOf(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += x;
  return v.empty() ? 0.0 : s / double(v.size());
}

// ---- error against tessellation (Jin, Lewis and West 2005, figures 5-10) --------------------------

void tessellationSection(Out& out) {
  const int cols = 3, pw = 400, ph = 280;
  std::string body;
  out.md << "## Error against tessellation\n\n"
         << "Mean angle (degrees) between each weighting's vertex normals and the surface's exact normals, "
            "weld off, crease off; solid lines regular tessellations, dashed irregular (jittered vertices, "
            "random diagonals). The best weighting at each size is in bold.\n\n"
         << "![error against tessellation](tessellation.svg)\n\n"
         << "| surface | tessellation | triangles | uniform | area | angle | max "
            "|\n|---|---|---:|---:|---:|---:|---:|\n";
  std::size_t panelIndex = 0;
  for (SurfaceKind kind : surfaceKinds()) {
    svg::Plot plot{toString(kind), "triangles", "mean error (deg)", true, true, {}, {}};
    for (bool irregular : {false, true}) {
      std::vector<svg::Series> lines(4);
      for (std::size_t w = 0; w < 4; ++w)
        lines[w] = {toString(kWeightings[w]) + std::string(irregular ? ", irregular" : ", regular"),
                    svg::colorFor(w),
                    irregular,
                    true,
                    true,
                    {}};
      for (long n : out.options->sizes) {
        const Mesh mesh = makeSurfaceMesh({kind, n, irregular, 1});
        const auto tris = long(mesh.triangleCount());
        double mean[4], best = 1e300;
        for (std::size_t w = 0; w < 4; ++w) {
          const std::vector<float> e =
              normalDifferenceDeg(mesh, {NormalMode::Vertex, kWeightings[w], false, 180.0f});
          mean[w] = meanOf(e);
          best = std::min(best, mean[w]);
          lines[w].points.emplace_back(double(tris), std::max(mean[w], 1e-6));
          const char* tess = irregular ? "irregular" : "regular";
          out.row("tessellation", toString(kind), tess, tris, toString(kWeightings[w]), "mean_deg", mean[w],
                  "deg");
          out.row("tessellation", toString(kind), tess, tris, toString(kWeightings[w]), "max_deg",
                  e.empty() ? 0.0 : *std::max_element(e.begin(), e.end()), "deg");
        }
        out.md << "| " << toString(kind) << " | " << (irregular ? "irregular" : "regular") << " | " << tris;
        for (double m : mean) out.md << " | " << (m == best ? "**" + fmt(m) + "**" : fmt(m));
        out.md << " |\n";
        out.progress(std::string("tessellation: ") + toString(kind) +
                     (irregular ? " irregular " : " regular ") + std::to_string(tris));
      }
      for (auto& l : lines) plot.series.push_back(l);
    }
    body += svg::panel(plot, int(panelIndex % cols) * pw, int(panelIndex / cols) * ph, pw, ph);
    ++panelIndex;
  }
  out.md << "\n";
  out.svgs.emplace_back("tessellation.svg", svg::document(body, cols * pw, 2 * ph));
}

// ---- rendered pictures ----------------------------------------------------------------------------

std::vector<std::uint8_t> renderPixels(const Scene& scene, const Settings& s, int w, int h) {
  Renderer renderer(RendererOptions{false});
  renderer.setScene(&scene);
  OffscreenTarget target(w, h, 0);
  renderer.draw(s, target.renderTarget());
  return target.readRgba();
}

std::vector<std::uint8_t> coverageOf(const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> c(rgba.size() / 4);
  for (std::size_t p = 0; p < c.size(); ++p) c[p] = rgba[p * 4] || rgba[p * 4 + 1] || rgba[p * 4 + 2];
  return c;
}

Settings reportSettings(int w, int h) {
  Settings s;
  s.output.width = w;
  s.output.height = h;
  s.light.direction = {0.5f, -0.4f, -0.7f};  // from the upper left, in front: a gradient across the surface
  s.light.ambientIntensity = 0.1f;
  return s;
}

void shadingSection(Out& out) {
  const int w = out.options->width, h = out.options->height;
  Settings s = reportSettings(w, h);
  svg::Plot plot{"Gouraud against per-fragment shading",
                 "triangles",
                 "pixel error against the exact picture (1/255)",
                 true,
                 true,
                 {},
                 {{1.0, "1/255"}}};
  out.md
      << "## Gouraud against per-fragment shading\n\n"
      << "Per pixel, the largest channel difference (1/255 steps) from the exact picture (a ray per pixel "
         "against the analytic surface, its exact normal, the same lighting), over pixels both cover and a "
         "pixel in from either silhouette; vertex normals are the exact ones (file mode), so what differs is "
         "where the cosine is taken. "
      << w << "x" << h << ", light from the upper left.\n\n"
      << "![Gouraud against per-fragment](shading.svg)\n\n"
      << "| surface | triangles | fragment mean | fragment p99 | fragment max | vertex mean | vertex p99 | "
         "vertex max |\n"
         "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  std::size_t color = 0;
  std::string summary;
  for (SurfaceKind kind : {SurfaceKind::UvSphere, SurfaceKind::Ellipsoid, SurfaceKind::Torus}) {
    svg::Series fragMean{
        std::string(toString(kind)) + " fragment mean", svg::colorFor(color), false, true, true, {}};
    svg::Series vertMean{
        std::string(toString(kind)) + " vertex mean", svg::colorFor(color), true, true, true, {}};
    ++color;
    long vertexWithin = -1, fragmentWithin = -1;
    for (long n : out.options->shadingSizes) {
      const Scene scene = makeSurfaceScene({kind, n, false, 1});
      // Per scene: the camera frames the mesh's own bounds, which a coarse mesh draws in.
      const std::optional<ExactImage> exact = exactImage(scene, s, w, h);
      const auto tris = long(scene.meshes[0].triangleCount());
      ErrorStat e[2];
      for (int v = 0; v < 2; ++v) {
        s.shading = v ? Shading::Vertex : Shading::Fragment;
        const std::vector<std::uint8_t> px = renderPixels(scene, s, w, h);
        e[v] = pixelErrorStat(px, exact->rgba, interiorMask(exact->covered, coverageOf(px), w, h, 1));
        for (const auto& [metric, value] :
             {std::pair<const char*, double>{"mean", e[v].mean}, {"p99", e[v].p99}, {"max", e[v].max}})
          out.row("shading", toString(kind), "regular", tris, v ? "vertex" : "fragment", metric, value,
                  "1/255");
      }
      fragMean.points.emplace_back(double(tris), std::max(e[0].mean, 1e-4));
      vertMean.points.emplace_back(double(tris), std::max(e[1].mean, 1e-4));
      if (fragmentWithin < 0 && e[0].max <= 1.0) fragmentWithin = tris;
      if (vertexWithin < 0 && e[1].max <= 1.0) vertexWithin = tris;
      out.md << "| " << toString(kind) << " | " << tris << " | " << fmt(e[0].mean) << " | " << e[0].p99
             << " | " << e[0].max << " | " << fmt(e[1].mean) << " | " << e[1].p99 << " | " << e[1].max
             << " |\n";
      out.progress(std::string("shading: ") + toString(kind) + " " + std::to_string(tris));
    }
    auto within = [](long t) {
      return t < 0 ? std::string("not within the sweep") : "from " + std::to_string(t) + " triangles";
    };
    summary += std::string("- ") + toString(kind) + ": per-fragment within 1/255 everywhere (max <= 1) " +
               within(fragmentWithin) + ", per-vertex " + within(vertexWithin) + ".\n";
    plot.series.push_back(fragMean);
    plot.series.push_back(vertMean);
  }
  out.md << "\n" << summary << "\n";
  out.svgs.emplace_back("shading.svg", svg::document(svg::panel(plot, 0, 0, 640, 420), 640, 420));
}

// ---- the normal-matrix shortcut -------------------------------------------------------------------

void normalMatrixSection(Out& out) {
  const Mesh sphere = makeSurfaceMesh({SurfaceKind::UvSphere, 20000, false, 1});
  svg::Plot plot{"The world matrix as the normal matrix under diag(k, 1, 1)",
                 "scale ratio 1:k",
                 "angle to the inverse transpose (deg)",
                 false,
                 false,
                 {},
                 {}};
  svg::Series maxS{"largest, measured", svg::colorFor(0), false, false, true, {}};
  svg::Series meanS{"mean, measured", svg::colorFor(1), false, true, true, {}};
  svg::Series formula{"atan(k) - atan(1/k)", "#888", true, true, false, {}};
  out.md << "## The normal-matrix shortcut\n\n"
         << "The world matrix used as the normal matrix (the seed's shortcut) against the inverse transpose, "
            "over the 20,000-triangle sphere's exact normals, scaled by diag(k, 1, 1). The largest angle is "
            "atan(k) - atan(1/k), at 45 degrees to the stretched axis.\n\n![normal "
            "matrix](normal_matrix.svg)\n\n"
         << "| ratio | mean (deg) | max (deg) | atan(k) - atan(1/k) |\n|---|---:|---:|---:|\n";
  for (int k = 1; k <= 10; ++k) {
    const glm::mat4 world = glm::scale(glm::mat4(1.0f), glm::vec3(float(k), 1.0f, 1.0f));
    const glm::dmat3 exact(normalMatrix(world, NormalMatrixMode::InverseTranspose)),
        shortcut(normalMatrix(world, NormalMatrixMode::World));
    double sum = 0.0, worst = 0.0;
    for (const glm::vec3& n : sphere.normals) {
      const glm::dvec3 a = exact * glm::dvec3(n), b = shortcut * glm::dvec3(n);
      const double angle = glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
      sum += angle;
      worst = std::max(worst, angle);
    }
    const double mean = sum / double(sphere.normals.size());
    const double expected = glm::degrees(std::atan(double(k)) - std::atan(1.0 / k));
    maxS.points.emplace_back(k, worst);
    meanS.points.emplace_back(k, mean);
    formula.points.emplace_back(k, expected);
    out.row("normal_matrix", "uvsphere", "regular", long(sphere.triangleCount()), "world", "mean_deg", mean,
            "deg");
    out.row("normal_matrix", "uvsphere", "regular", long(sphere.triangleCount()), "world", "max_deg", worst,
            "deg");
    out.md << "| 1:" << k << " | " << fmt(mean) << " | " << fmt(worst) << " | " << fmt(expected) << " |\n";
  }
  out.progress("normal matrix: 1:1 to 1:10");
  plot.series = {maxS, meanS, formula};
  out.md << "\n";
  out.svgs.emplace_back("normal_matrix.svg", svg::document(svg::panel(plot, 0, 0, 560, 380), 560, 380));
}

// ---- error against time -----------------------------------------------------------------------------

// The points on the lower-left boundary: no other point is both cheaper and more accurate.
std::vector<std::pair<double, double>> paretoFront(std::vector<std::pair<double, double>> pts) {
  std::sort(pts.begin(), pts.end());
  std::vector<std::pair<double, double>> front;
  for (const auto& p : pts)
    if (front.empty() || p.second < front.back().second) front.push_back(p);
  return front;
}

void costRows(Out& out, const AccuracyReport& r, const std::string& surface, bool msaaOnly) {
  for (const AccuracyOptionReport& o : r.options)
    for (const AccuracyChoice& c : o.choices) {
      if (msaaOnly && o.option != AccuracyOption::Msaa) continue;
      const std::string choice = std::string(toString(o.option)) + ":" + c.name;
      out.row("cost", surface, "", 0, choice, "cost_ms", c.costMs, "ms");
      out.row("cost", surface, "", 0, choice, "cost_min_ms", c.costMinMs, "ms");
      out.row("cost", surface, "", 0, choice, "cost_max_ms", c.costMaxMs, "ms");
      if (c.error.measured) out.row("cost", surface, "", 0, choice, "error_mean", c.error.mean, o.errorUnit);
      if (c.error.measured) out.row("cost", surface, "", 0, choice, "error_p99", c.error.p99, o.errorUnit);
      if (c.pixelError.measured)
        out.row("cost", surface, "", 0, choice, "pixel_error_mean", c.pixelError.mean, "1/255");
      out.md << "| " << toString(o.option) << " | " << c.name << (c.current ? " (current)" : "") << " | "
             << (c.error.measured ? fmt(c.error.mean) + " / " + fmt(c.error.p99) + " / " + fmt(c.error.max) +
                                        " " + o.errorUnit
                                  : "-")
             << " | "
             << (c.pixelError.measured ? fmt(c.pixelError.mean) + " / " + fmt(c.pixelError.p99) : "-")
             << " | " << fmt(c.costMs, 3) << " (" << fmt(c.costMinMs, 3) << " - " << fmt(c.costMaxMs, 3)
             << ") | " << c.note << " |\n";
    }
}

svg::Plot paretoPlot(const std::string& title, const std::string& yLabel,
                     std::vector<std::pair<double, double>> pts, const std::vector<std::string>& names) {
  svg::Plot plot{title, "cost (ms, median)", yLabel, true, false, {}, {}};
  for (std::size_t i = 0; i < pts.size(); ++i)
    plot.series.push_back({names[i], svg::colorFor(i), false, false, true, {pts[i]}});
  plot.series.push_back({"Pareto front", "#888", true, true, false, paretoFront(pts)});
  return plot;
}

// Over 80 lines: two measurements and the four plots and tables drawn from them, in reading order.
void costSection(Out& out) {
  const int w = out.options->width, h = out.options->height;
  AccuracyOptions o;
  o.width = w;
  o.height = h;
  o.msaaChoices = {0, 2, 4, 8, 16};
  // More rounds than the editor's quick look: the report's costs should hold on a busy machine.
  o.runs = 15;
  o.frames = 9;
  o.budgetMs = 4000.0;
  Settings s = reportSettings(w, h);
  s.normals.mode = NormalMode::Vertex;
  const std::string source = "builtin:ellipsoid:200000:irregular";
  const Scene ellipsoid = makeSurfaceScene(parseSurfaceSpec("ellipsoid:200000:irregular"));
  const AccuracyReport r = measureAccuracy(ellipsoid, s, o);
  out.progress("costs: " + source);
  const Scene cylinder = makeSurfaceScene(parseSurfaceSpec("cylinder:20000"));
  const AccuracyReport rc = measureAccuracy(cylinder, s, o);
  out.progress("costs: builtin:cylinder:20000");

  std::vector<std::pair<double, double>> normals, frames;
  std::vector<std::string> normalNames, frameNames;
  for (const AccuracyOptionReport& opt : r.options)
    for (const AccuracyChoice& c : opt.choices) {
      const std::string name = std::string(toString(opt.option)) + " " + c.name;
      if ((opt.option == AccuracyOption::Weighting || opt.option == AccuracyOption::Weld) &&
          c.error.measured) {
        normals.emplace_back(c.costMs, c.error.mean);
        normalNames.push_back(name);
      } else if (opt.option == AccuracyOption::Msaa && c.pixelError.measured) {
        frames.emplace_back(c.costMs, c.pixelError.mean);
        frameNames.push_back(name + "x");
      }
    }
  std::string body =
      svg::panel(paretoPlot("Normals: " + source, "mean error (deg)", normals, normalNames), 0, 0, 480, 340);
  body += svg::panel(paretoPlot("Frames " + std::to_string(w) + "x" + std::to_string(h) + ": MSAA",
                                "mean error at the silhouette (1/255)", frames, frameNames),
                     480, 0, 480, 340);
  out.svgs.emplace_back("pareto.svg", svg::document(body, 960, 340));

  svg::Plot msaa{"MSAA: error at the silhouette against time",
                 "frame with resolve and readback (ms)",
                 "error over edge pixels (1/255)",
                 false,
                 false,
                 {},
                 {}};
  std::size_t color = 0;
  for (const auto& [name, rep] :
       {std::pair<std::string, const AccuracyReport*>{"ellipsoid", &r}, {"cylinder", &rc}}) {
    svg::Series mean{name + " mean", svg::colorFor(color), false, true, true, {}},
        p99{name + " p99", svg::colorFor(color), true, true, true, {}};
    ++color;
    for (const AccuracyChoice& c : rep->find(AccuracyOption::Msaa)->choices) {
      mean.points.emplace_back(c.costMs, c.error.mean);
      p99.points.emplace_back(c.costMs, c.error.p99);
    }
    msaa.series.push_back(mean);
    msaa.series.push_back(p99);
  }
  out.svgs.emplace_back("msaa.svg", svg::document(svg::panel(msaa, 0, 0, 560, 380), 560, 380));

  const std::string header =
      "| option | choice | error mean / p99 / max | pixel error mean / p99 (1/255) | cost ms, median (min - "
      "max) | note |\n"
      "|---|---|---|---|---|---|\n";
  out.md
      << "## Error against time\n\n"
      << "`measureAccuracy` (what the editor's Accuracy panel and `--accuracy` show) on " << source
      << ", vertex normals, " << w << "x" << h
      << ": each choice's error and its cost, the costs the median of rounds that alternate between the "
         "choices "
         "after a warm-up, with their spread. Left, the normals (error in degrees against the exact normals, "
         "cost of building them); right, the frames with each MSAA (pixel error at the silhouette against "
         "the exact, area-averaged picture; cost of a frame with its resolve and readback). "
         "The grey line is the Pareto front: no choice off it is both cheaper and more accurate than one on "
         "it.\n\n![error against time](pareto.svg)\n\n"
      << header;
  costRows(out, r, "ellipsoid", false);
  out.md << "\n## MSAA\n\nError over edge pixels only (the silhouette, a pixel either side) against a "
            "16-samples-a-"
            "pixel render, against the frame's cost; the ellipsoid above and the capped cylinder (sharp "
            "rims).\n\n"
            "![MSAA](msaa.svg)\n\n"
         << header;
  costRows(out, rc, "cylinder", true);
  out.md << "\n";
}

}  // namespace

std::vector<std::string> writeAccuracyReport(const std::string& dir, const AccuracyReportOptions& options) {
  Out out;
  out.options = &options;
  out.steps = int(surfaceKinds().size() * 2 * options.sizes.size() + 3 * options.shadingSizes.size() + 1 + 2);
  Machine machine = describeMachine();
  out.csv << "section,surface,tessellation,triangles,choice,metric,value,unit\n";
  std::ostringstream sections;
  tessellationSection(out);
  shadingSection(out);
  normalMatrixSection(out);
  costSection(out);
  machine.loadEnd = firstLine("/proc/loadavg", "");
  const double seconds = secondsSince(out.start);

  std::ostringstream md;
  md << "# LightLab accuracy report\n\n"
     << "Written by `lightlab-render --accuracy-report`; every figure below comes from that run.\n\n"
     << "- machine: " << machine.uname << "\n- CPU: " << machine.cpu << " (" << machine.cores
     << " logical cores)\n"
     << "- GL renderer: " << machine.gl << "\n- date: " << machine.date << "\n- commit: " << machine.commit
     << "\n"
     << "- load average (1, 5, 15 min) at the start: " << machine.loadStart
     << "; at the end: " << machine.loadEnd << "\n"
     << "- the whole report took " << fmt(seconds, 3) << " s\n\n"
     << "Timings are whatever this machine gave while it ran; compare costs within one table (measured in "
        "the "
        "same run, alternating), not across machines.\n\n"
     << out.md.str();
  std::filesystem::create_directories(dir);
  std::vector<std::string> written;
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    writeFileAtomically(path, text);
    written.push_back(path);
  };
  write("report.md", md.str());
  write("report.csv", out.csv.str());
  for (const auto& [name, doc] : out.svgs) write(name, doc);
  return written;
}

}  // namespace lightlab

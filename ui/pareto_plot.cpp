#include "pareto_plot.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "accuracy_panel.hpp"
#include "ui_map.hpp"

namespace lightlab {

namespace {

// Below this a cost is noise on a log axis (the normal matrix takes nanoseconds a frame).
constexpr double kMinCostMs = 1e-4;

double plotCost(double ms) {
  return std::max(kMinCostMs, std::isfinite(ms) ? ms : kMinCostMs);
}

std::string printf1(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// An error with the digits that matter: degrees below a tenth matter, pixels are whole steps.
std::string formatError(double v, PlotAxis axis) {
  if (axis == PlotAxis::Pixels) return printf1(v < 10.0 ? "%.2f" : "%.0f", v);
  return printf1(v < 0.1 ? "%.3f" : v < 10.0 ? "%.2f" : "%.1f", v);
}

}  // namespace

PlotAxis defaultPlotAxis(const AccuracyReport& report) {
  for (const AccuracyOptionReport& o : report.options)
    for (const AccuracyChoice& c : o.choices)
      if (c.pixelError.measured) return PlotAxis::Pixels;
  return PlotAxis::Degrees;
}

bool showsExactPixelError(const AccuracyOptionReport& option, const AccuracyChoice& choice) {
  return choice.pixelError.measured && option.option != AccuracyOption::Msaa;
}

bool errorOnAxis(const AccuracyOptionReport& option, const AccuracyChoice& choice, PlotAxis axis,
                 double& out) {
  if (axis == PlotAxis::Pixels && showsExactPixelError(option, choice)) {
    out = choice.pixelError.mean;
    return true;
  }
  const bool unitMatches = (option.errorUnit == "deg") == (axis == PlotAxis::Degrees);
  if (!unitMatches || !choice.error.measured) return false;
  out = choice.error.mean;
  return std::isfinite(out);
}

std::vector<std::size_t> paretoFront(const std::vector<glm::dvec2>& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = i;
  // By cost, then error, then index: a sweep keeps each point strictly closer than all cheaper ones.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x != p[b].x ? p[a].x < p[b].x : p[a].y < p[b].y;
  });
  std::vector<std::size_t> front;
  double best = INFINITY;
  for (std::size_t i : order) {
    if (p[i].y < best) {
      front.push_back(i);
      best = p[i].y;
    }
  }
  return front;
}

std::vector<PlotPoint> plotPoints(const AccuracyReport& report, PlotAxis axis, const Settings& settings) {
  std::vector<PlotPoint> points;
  for (std::size_t o = 0; o < report.options.size(); ++o) {
    const AccuracyOptionReport& opt = report.options[o];
    const std::size_t first = points.size();
    for (std::size_t c = 0; c < opt.choices.size(); ++c) {
      const AccuracyChoice& ch = opt.choices[c];
      PlotPoint p;
      if (!errorOnAxis(opt, ch, axis, p.error) || !std::isfinite(ch.costMs)) continue;
      p.option = o;
      p.choice = c;
      p.costMs = plotCost(ch.costMs);
      const bool spread = ch.costMaxMs > ch.costMinMs && ch.costMinMs > 0.0;
      p.costMinMs = spread ? plotCost(ch.costMinMs) : p.costMs;
      p.costMaxMs = spread ? plotCost(ch.costMaxMs) : p.costMs;
      p.current = isCurrentChoice(opt.option, ch.name, settings);
      points.push_back(p);
    }
    std::vector<glm::dvec2> pts;
    for (std::size_t i = first; i < points.size(); ++i) pts.emplace_back(points[i].costMs, points[i].error);
    for (std::size_t i : paretoFront(pts)) points[first + i].onFront = true;
  }
  return points;
}

glm::vec2 PlotMapping::toScreen(double costMs, double error) const {
  // Points arrive clamped (plotPoints); the grid's decades below kMinCostMs must not be.
  const double tx =
      (std::log10(std::max(costMs, 1e-12)) - logCostMin) / std::max(1e-9, logCostMax - logCostMin);
  const double ty = error / std::max(1e-12, errorMax);
  return {float(min.x + tx * (max.x - min.x)), float(max.y - ty * (max.y - min.y))};
}

PlotMapping fitMapping(const std::vector<PlotPoint>& points, glm::vec2 min, glm::vec2 max) {
  PlotMapping m;
  m.min = min;
  m.max = max;
  if (points.empty()) return m;
  double lo = INFINITY, hi = -INFINITY, err = 0.0;
  for (const PlotPoint& p : points) {
    lo = std::min(lo, std::log10(p.costMinMs));
    hi = std::max(hi, std::log10(p.costMaxMs));
    err = std::max(err, p.error);
  }
  // Whole decades, so the grid lines fall on 0.01, 0.1, 1, 10 ms.
  m.logCostMin = std::floor(lo - 0.05);
  m.logCostMax = std::max(m.logCostMin + 1.0, std::ceil(hi + 0.05));
  m.errorMax = err > 0.0 ? err * 1.15 : 1.0;
  return m;
}

int hitTest(const std::vector<PlotPoint>& points, const PlotMapping& mapping, glm::vec2 mouse, float radius) {
  int best = -1;
  float bestD2 = radius * radius;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::vec2 d = mapping.toScreen(points[i].costMs, points[i].error) - mouse;
    const float d2 = glm::dot(d, d);
    if (d2 <= bestD2) {
      bestD2 = d2;
      best = int(i);
    }
  }
  return best;
}

std::string choiceLabel(AccuracyOption option, const std::string& choice) {
  switch (option) {
    case AccuracyOption::Weighting:
      if (choice == "uniform") return "smooth normals, every face counts the same";
      if (choice == "area") return "smooth normals weighted by face area";
      if (choice == "angle") return "smooth normals weighted by angle";
      if (choice == "max") return "smooth normals weighted by Max's rule";
      break;
    case AccuracyOption::Weld:
      return choice == "on" ? "seams joined before smoothing" : "seams kept apart";
    case AccuracyOption::Shading:
      if (choice == "fragment") return "lighting computed per pixel";
      if (choice == "vertex") return "lighting per corner, blended across";
      break;
    case AccuracyOption::Msaa:
      return multisampled(std::atoi(choice.c_str())) ? "edge smoothing " + choice + "x" : "no edge smoothing";
    case AccuracyOption::NormalMatrix:
      if (choice == "inverse-transpose") return "normals bent correctly under stretching";
      if (choice == "world") return "normals stretched with the model (seed's shortcut)";
      break;
  }
  return choice;
}

std::string formatMs(double ms) {
  if (!std::isfinite(ms) || ms < 0.0) return "?";
  if (ms < 0.001) return "< 0.001 ms";
  const char* f = ms >= 100.0 ? "%.0f ms" : ms >= 10.0 ? "%.1f ms" : ms >= 1.0 ? "%.2f ms" : "%.3f ms";
  return printf1(f, ms);
}

std::string pointTooltip(const AccuracyOptionReport& option, const AccuracyChoice& choice, PlotAxis axis) {
  std::string text = choiceLabel(option.option, choice.name);
  if (!choice.note.empty()) text += " (" + choice.note + ")";
  const bool pixels = axis == PlotAxis::Pixels && showsExactPixelError(option, choice);
  const ErrorStat& e = pixels ? choice.pixelError : choice.error;
  if (e.measured) {
    const PlotAxis unit = pixels || option.errorUnit != "deg" ? PlotAxis::Pixels : PlotAxis::Degrees;
    const std::string u = unit == PlotAxis::Pixels ? " of 255" : " deg";
    std::string what = unit == PlotAxis::Pixels ? "\nthe picture is off by " : "\nthe normals are off by ";
    if (!pixels && option.measure == AccuracyOptionReport::Measure::DifferenceFromFile)
      what = "\ndiffers from the file's normals by ";
    else if (!pixels && option.measure == AccuracyOptionReport::Measure::Disagreement)
      what = "\nthe methods disagree by ";
    text += what + formatError(e.mean, unit) + u + " on average, " + formatError(e.max, unit) + " at worst";
    if (e.p99 > 0.0)
      text += "\n99% of " + std::string(pixels ? "pixels" : "samples") + " within " +
              formatError(e.p99, unit) + u;
  } else {
    text += "\nnothing exact to compare with";
  }
  if (choice.pixelError.measured && !showsExactPixelError(option, choice))
    text += "\nagainst the exact surface " + formatError(choice.pixelError.mean, PlotAxis::Pixels) +
            " of 255 on average: mostly the mesh's facets at the outline";
  text += "\ntakes " + formatMs(choice.costMs);
  if (choice.costMaxMs > choice.costMinMs && choice.costMinMs > 0.0)
    text += " (" + formatMs(choice.costMinMs) + " to " + formatMs(choice.costMaxMs) + " over the rounds)";
  text += choice.reference ? "\nthis is the reference" : "";
  return text;
}

Settings applyChoice(const Settings& current, AccuracyOption option, const AccuracyChoice& choice) {
  Settings s = current;
  const bool filled = !(choice.settings == Settings{});
  const Settings& from = choice.settings;
  switch (option) {
    case AccuracyOption::Weighting: {
      Weighting w = current.normals.weighting;
      if (filled)
        w = from.normals.weighting;
      else
        fromString(choice.name, w);
      s.normals.weighting = w;
      s.normals.mode = NormalMode::Vertex;
      break;
    }
    case AccuracyOption::Weld:
      s.normals.weld = filled ? from.normals.weld : choice.name == "on";
      s.normals.mode = NormalMode::Vertex;
      break;
    case AccuracyOption::Shading:
      if (filled)
        s.shading = from.shading;
      else
        fromString(choice.name, s.shading);
      break;
    case AccuracyOption::Msaa: {
      int n = filled ? from.output.msaa : std::atoi(choice.name.c_str());
      s.output.msaa = n <= 1 ? 0 : n;
      break;
    }
    case AccuracyOption::NormalMatrix:
      if (filled)
        s.normalMatrix = from.normalMatrix;
      else
        fromString(choice.name, s.normalMatrix);
      break;
  }
  return s;
}

// ---- drawing -------------------------------------------------------------------------------------

namespace {

// One colour per option, told apart on the dark theme.
ImU32 optionColor(std::size_t option) {
  static const ImU32 colors[] = {IM_COL32(90, 170, 255, 255), IM_COL32(120, 220, 140, 255),
                                 IM_COL32(255, 150, 80, 255), IM_COL32(230, 110, 200, 255),
                                 IM_COL32(240, 220, 90, 255)};
  return colors[option % (sizeof colors / sizeof colors[0])];
}

// The UI map's name of an option (render's toString would link the measurement into lightlab_ui).
const char* optionKey(AccuracyOption o) {
  static const char* const keys[] = {"weighting", "weld", "shading", "msaa", "normal-matrix"};
  return keys[int(o)];
}

ImVec2 im(glm::vec2 v) {
  return {v.x, v.y};
}

void drawAxes(ImDrawList* dl, const PlotMapping& m, PlotAxis axis) {
  const ImU32 grid = IM_COL32(255, 255, 255, 30), text = IM_COL32(200, 200, 200, 255);
  dl->AddRect(im(m.min), im(m.max), IM_COL32(255, 255, 255, 80));
  for (int k = int(m.logCostMin); k <= int(m.logCostMax); ++k) {
    const float x = m.toScreen(std::pow(10.0, k), 0.0).x;
    dl->AddLine(ImVec2(x, m.min.y), ImVec2(x, m.max.y), grid);
    char label[32];
    std::snprintf(label, sizeof label, "%g ms", std::pow(10.0, k));
    const float tw = ImGui::CalcTextSize(label).x;
    dl->AddText(ImVec2(std::min(x - tw * 0.5f, m.max.x + 6.0f - tw), m.max.y + 2.0f), text, label);
  }
  for (int i = 0; i <= 2; ++i) {
    const double e = m.errorMax * i / 2.0 / 1.15;
    const float y = m.toScreen(1.0, e).y;
    dl->AddLine(ImVec2(m.min.x, y), ImVec2(m.max.x, y), grid);
    const std::string label = formatError(e, axis);
    dl->AddText(ImVec2(m.min.x - ImGui::CalcTextSize(label.c_str()).x - 4.0f, y - 7.0f), text, label.c_str());
  }
}

}  // namespace

// Draw order: axes, each option's front, spread bars, points, then the current choice's ring on top.
int paretoPlot(const AccuracyReport& report, const std::vector<PlotPoint>& points, PlotAxis axis,
               float height) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = std::max(200.0f, ImGui::GetContentRegionAvail().x);
  ImGui::InvisibleButton("##pareto", ImVec2(width, height));
  UiMap::item("accuracy plot");
  const bool hovered = ImGui::IsItemHovered(), clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const glm::vec2 lo(origin.x + 46.0f, origin.y + 6.0f),
      hi(origin.x + width - 8.0f, origin.y + height - 20.0f);
  dl->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(20, 20, 26, 255));
  const PlotMapping m = fitMapping(points, lo, hi);
  drawAxes(dl, m, axis);

  for (std::size_t o = 0; o < report.options.size(); ++o) {
    std::vector<const PlotPoint*> front;
    for (const PlotPoint& p : points)
      if (p.option == o && p.onFront) front.push_back(&p);
    std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->costMs < b->costMs; });
    for (std::size_t i = 1; i < front.size(); ++i)
      dl->AddLine(im(m.toScreen(front[i - 1]->costMs, front[i - 1]->error)),
                  im(m.toScreen(front[i]->costMs, front[i]->error)),
                  optionColor(o) & IM_COL32(255, 255, 255, 150), 1.5f);
  }
  const int hot =
      hovered ? hitTest(points, m, {ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y}, 8.0f) : -1;
  std::vector<glm::vec2> labelled;  // where names went: a second one on the same spot would garble both
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PlotPoint& p = points[i];
    const ImU32 c = optionColor(p.option);
    const glm::vec2 at = m.toScreen(p.costMs, p.error);
    if (p.costMaxMs > p.costMinMs)
      dl->AddLine(im(m.toScreen(p.costMinMs, p.error)), im(m.toScreen(p.costMaxMs, p.error)),
                  c & IM_COL32(255, 255, 255, 120), 3.0f);
    if (p.onFront)
      dl->AddCircleFilled(im(at), 4.5f, c, 12);
    else
      dl->AddCircle(im(at), 4.0f, c, 12, 1.5f);
    if (p.current || int(i) == hot) {
      dl->AddCircle(im(at), 8.0f, int(i) == hot ? IM_COL32(255, 255, 255, 255) : IM_COL32(255, 220, 120, 255),
                    16, 2.0f);
      const std::string& name = report.options[p.option].choices[p.choice].name;
      const bool taken = std::any_of(labelled.begin(), labelled.end(),
                                     [&](glm::vec2 q) { return glm::length(q - at) < 14.0f; });
      if (!taken || int(i) == hot)
        dl->AddText(ImVec2(at.x + 9.0f, at.y - 16.0f), IM_COL32(255, 235, 190, 255), name.c_str());
      labelled.push_back(at);
    }
    if (UiMap::enabled()) {
      char pos[48];
      std::snprintf(pos, sizeof pos, "%.0f %.0f", at.x, at.y);
      UiMap::value(("plot." + std::string(optionKey(report.options[p.option].option)) + "." +
                    report.options[p.option].choices[p.choice].name)
                       .c_str(),
                   pos);
    }
  }
  if (hot >= 0) {
    const AccuracyOptionReport& o = report.options[points[std::size_t(hot)].option];
    const AccuracyChoice& c = o.choices[points[std::size_t(hot)].choice];
    ImGui::SetTooltip("%s\n%s", pointTooltip(o, c, axis).c_str(),
                      points[std::size_t(hot)].current ? "(in use)" : "click to use it (Ctrl+Z undoes)");
  }
  // The legend: one swatch per option that has points.
  float x = lo.x + 6.0f;
  for (std::size_t o = 0; o < report.options.size(); ++o) {
    if (std::none_of(points.begin(), points.end(), [&](const PlotPoint& p) { return p.option == o; }))
      continue;
    const char* label = accuracyOptionLabel(report.options[o].option);
    dl->AddCircleFilled(ImVec2(x + 4.0f, lo.y + 10.0f), 4.0f, optionColor(o), 12);
    dl->AddText(ImVec2(x + 11.0f, lo.y + 3.0f), IM_COL32(220, 220, 220, 255), label);
    x += 22.0f + ImGui::CalcTextSize(label).x;
  }
  return clicked ? hot : -1;
}

}  // namespace lightlab

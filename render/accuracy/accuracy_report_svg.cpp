#include "accuracy_report_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace lightlab::report_svg {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

std::string label(double v) {
  char buf[32];
  const double a = std::abs(v);
  if (a != 0.0 && (a < 1e-3 || a >= 1e5))
    std::snprintf(buf, sizeof buf, "%.0e", v);
  else
    std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// An axis: the data range padded and its ticks.
struct Axis {
  bool log = false;
  double lo = 0.0, hi = 1.0;
  double map(double v, double a, double b) const {  // data -> pixels between a and b
    const double t =
        log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
    return a + t * (b - a);
  }
  std::vector<double> ticks() const {
    std::vector<double> t;
    if (log) {
      for (double d = std::pow(10.0, std::floor(std::log10(lo))); d <= hi * 1.0001; d *= 10.0)
        if (d >= lo * 0.9999) t.push_back(d);
      if (t.size() < 2)
        for (double d = std::pow(10.0, std::floor(std::log10(lo))); d <= hi; d *= 10.0)
          for (double m : {2.0, 5.0})
            if (d * m >= lo && d * m <= hi) t.push_back(d * m);
      std::sort(t.begin(), t.end());
      return t;
    }
    const double raw = (hi - lo) / 5.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / mag < 2 ? 2 * mag : raw / mag < 5 ? 5 * mag : 10 * mag;
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) t.push_back(v);
    return t;
  }
};

Axis axisFor(const Plot& p, bool x) {
  Axis a;
  a.log = x ? p.logX : p.logY;
  double lo = std::numeric_limits<double>::max(), hi = std::numeric_limits<double>::lowest();
  auto take = [&](double v) {
    if (!std::isfinite(v) || (a.log && v <= 0.0)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  };
  for (const Series& s : p.series)
    for (const auto& pt : s.points) take(x ? pt.first : pt.second);
  if (!x)
    for (const auto& h : p.hLines) take(h.first);
  if (lo > hi) lo = hi = a.log ? 1.0 : 0.0;
  if (a.log) {
    a.lo = std::pow(10.0, std::floor(std::log10(lo) + 1e-9));
    a.hi = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
    if (a.hi <= a.lo) a.hi = a.lo * 10.0;
  } else {
    const double pad = hi > lo ? 0.05 * (hi - lo) : 1.0;
    a.lo = lo >= 0.0 && lo - pad < 0.0 ? 0.0 : lo - pad;
    a.hi = hi + pad;
  }
  return a;
}

}  // namespace

const char* colorFor(std::size_t i) {
  static const char* kColors[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                  "#e69f00", "#56b4e9", "#000000"};
  return kColors[i % (sizeof kColors / sizeof kColors[0])];
}

// Over 80 lines: one drawing in order (frame, ticks, reference lines, series, legend); split, each part
// would need the same dozen coordinates handed to it.
std::string panel(const Plot& p, int x0, int y0, int w, int h) {
  const Axis ax = axisFor(p, true), ay = axisFor(p, false);
  // The legend takes a column right of the plot, so it never hides a point.
  const bool legend =
      std::any_of(p.series.begin(), p.series.end(), [](const Series& ser) { return !ser.name.empty(); });
  const double left = x0 + 58.0, right = x0 + w - 12.0 - (legend ? 140.0 : 0.0), top = y0 + 28.0,
               bottom = y0 + h - 40.0;
  std::string s = "<g font-family=\"sans-serif\" font-size=\"11\">\n";
  s += "<text x=\"" + num(x0 + w / 2.0) + "\" y=\"" + num(y0 + 16.0) +
       "\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" + escape(p.title) + "</text>\n";
  s += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(right - left) + "\" height=\"" +
       num(bottom - top) + "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (double t : ax.ticks()) {
    const double px = ax.map(t, left, right);
    s += "<line x1=\"" + num(px) + "\" y1=\"" + num(top) + "\" x2=\"" + num(px) + "\" y2=\"" + num(bottom) +
         "\" stroke=\"#ddd\"/><text x=\"" + num(px) + "\" y=\"" + num(bottom + 14) +
         "\" text-anchor=\"middle\">" + label(t) + "</text>\n";
  }
  for (double t : ay.ticks()) {
    const double py = ay.map(t, bottom, top);
    s += "<line x1=\"" + num(left) + "\" y1=\"" + num(py) + "\" x2=\"" + num(right) + "\" y2=\"" + num(py) +
         "\" stroke=\"#ddd\"/><text x=\"" + num(left - 4) + "\" y=\"" + num(py + 4) +
         "\" text-anchor=\"end\">" + label(t) + "</text>\n";
  }
  s += "<text x=\"" + num((left + right) / 2) + "\" y=\"" + num(bottom + 30) + "\" text-anchor=\"middle\">" +
       escape(p.xLabel) + "</text>\n";
  s += "<text transform=\"translate(" + num(x0 + 14.0) + "," + num((top + bottom) / 2) +
       ") rotate(-90)\" text-anchor=\"middle\">" + escape(p.yLabel) + "</text>\n";
  for (const auto& [y, text] : p.hLines) {
    if (ay.log && y <= 0.0) continue;
    const double py = ay.map(y, bottom, top);
    s += "<line x1=\"" + num(left) + "\" y1=\"" + num(py) + "\" x2=\"" + num(right) + "\" y2=\"" + num(py) +
         "\" stroke=\"#888\" stroke-dasharray=\"2,3\"/><text x=\"" + num(right - 4) + "\" y=\"" +
         num(py - 4) + "\" text-anchor=\"end\" fill=\"#666\">" + escape(text) + "</text>\n";
  }
  auto visible = [&](const std::pair<double, double>& pt) {
    return std::isfinite(pt.first) && std::isfinite(pt.second) && (!ax.log || pt.first > 0.0) &&
           (!ay.log || pt.second > 0.0);
  };
  for (const Series& ser : p.series) {
    std::string path;
    for (const auto& pt : ser.points) {
      if (!visible(pt)) continue;
      path += (path.empty() ? "M" : " L") + num(ax.map(pt.first, left, right)) + "," +
              num(ay.map(pt.second, bottom, top));
    }
    if (ser.line && !path.empty())
      s += "<path d=\"" + path + "\" fill=\"none\" stroke=\"" + ser.color + "\" stroke-width=\"1.6\"" +
           (ser.dashed ? " stroke-dasharray=\"5,3\"" : "") + "/>\n";
    if (ser.markers)
      for (const auto& pt : ser.points)
        if (visible(pt))
          s += "<circle cx=\"" + num(ax.map(pt.first, left, right)) + "\" cy=\"" +
               num(ay.map(pt.second, bottom, top)) + "\" r=\"2.6\" fill=\"" +
               (ser.dashed ? std::string("white") : ser.color) + "\" stroke=\"" + ser.color + "\"/>\n";
  }
  double ly = top + 10.0;
  const double lx = right + 8.0;
  for (const Series& ser : p.series) {
    if (ser.name.empty()) continue;
    s += "<line x1=\"" + num(lx) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" + num(lx + 18) + "\" y2=\"" +
         num(ly - 4) + "\" stroke=\"" + ser.color + "\" stroke-width=\"1.6\"" +
         (ser.dashed ? " stroke-dasharray=\"5,3\"" : "") + (ser.line ? "" : " stroke-opacity=\"0\"") + "/>";
    if (ser.markers)
      s += "<circle cx=\"" + num(lx + 9) + "\" cy=\"" + num(ly - 4) + "\" r=\"2.6\" fill=\"" +
           (ser.dashed ? std::string("white") : ser.color) + "\" stroke=\"" + ser.color + "\"/>";
    s += "<text x=\"" + num(lx + 22) + "\" y=\"" + num(ly) + "\">" + escape(ser.name) + "</text>\n";
    ly += 13.0;
  }
  return s + "</g>\n";
}

std::string document(const std::string& body, int w, int h) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(w) + "\" height=\"" +
         std::to_string(h) + "\" viewBox=\"0 0 " + std::to_string(w) + " " + std::to_string(h) +
         "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n" + body + "</svg>\n";
}

}  // namespace lightlab::report_svg

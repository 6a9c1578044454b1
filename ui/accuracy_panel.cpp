#include "accuracy_panel.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "ui_map.hpp"

namespace lightlab {

std::string formatAccuracyError(const ErrorStat& error, const std::string& unit) {
  if (!error.measured) return "no reference";
  char buf[64];
  // Degrees of normal error matter below a tenth; pixel differences are whole steps of 1/255.
  if (unit == "deg")
    std::snprintf(buf, sizeof buf, "%.3f / %.3f deg", error.mean, error.max);
  else
    std::snprintf(buf, sizeof buf, "%.2f / %.0f %s", error.mean, error.max, unit.c_str());
  return buf;
}

const char* accuracyOptionLabel(AccuracyOption option) {
  return enumLabel(option);
}

std::string measuredAgainst(const AccuracyOptionReport& o) {
  using M = AccuracyOptionReport::Measure;
  if (o.measure == M::DifferenceFromFile)
    return "the normals stored in the file (not exact: a difference, not an error)";
  if (o.measure == M::Disagreement) return "nothing exact: how far the smoothing methods disagree";
  switch (o.option) {
    case AccuracyOption::Weighting:
    case AccuracyOption::Weld:
      return "the surface's exact normals";
    case AccuracyOption::Shading:
      return "the picture lit per pixel";
    case AccuracyOption::Msaa:
      return "a picture with 16 samples a pixel";
    case AccuracyOption::NormalMatrix:
      return "normals bent by the exact (inverse transpose) rule";
  }
  return "";
}

std::string timeCovers(AccuracyOption option) {
  switch (option) {
    case AccuracyOption::Weighting:
    case AccuracyOption::Weld:
      return "recomputing the smooth normals of every mesh";
    case AccuracyOption::Shading:
      return "drawing one frame";
    case AccuracyOption::Msaa:
      return "drawing one frame with its edge smoothing";
    case AccuracyOption::NormalMatrix:
      return "bending the normals' matrices for one frame";
  }
  return "";
}

bool isCurrentChoice(AccuracyOption option, const std::string& choice, const Settings& settings) {
  switch (option) {
    case AccuracyOption::Weighting:
      return choice == toString(settings.normals.weighting);
    case AccuracyOption::Weld:
      return choice == (settings.normals.weld ? "on" : "off");
    case AccuracyOption::Shading:
      return choice == toString(settings.shading);
    case AccuracyOption::Msaa:
      return choice == std::to_string(outputSamples(settings.output));
    case AccuracyOption::NormalMatrix:
      return choice == toString(settings.normalMatrix);
  }
  return false;
}

namespace {

void measureRow(AccuracyPanelState& state, AccuracyPanelAction& action) {
  if (state.measuring) {
    ImGui::BeginDisabled(state.cancelling);
    action.cancel = ImGui::Button("Cancel##accuracy");
    UiMap::item("accuracy cancel");
    ImGui::EndDisabled();
    ImGui::SameLine();
    char overlay[64];
    // Without progress reports the bar says only that it is alive (the elapsed time).
    std::snprintf(overlay, sizeof overlay, "%s %.1f s", state.cancelling ? "cancelling" : "measuring",
                  state.elapsedS);
    ImGui::ProgressBar(state.progress > 0.0f ? state.progress : std::fmod(float(state.elapsedS) * 0.3f, 1.0f),
                       ImVec2(-1.0f, 0.0f), overlay);
    UiMap::value("accuracy progress", std::to_string(state.progress));
    UiMap::value("accuracy elapsed", overlay);
  } else {
    action.measure = ImGui::Button("Measure##accuracy");
    UiMap::item("accuracy measure");
    ImGui::SameLine();
    if (!state.status.empty())
      ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.4f, 1.0f), "%s", state.status.c_str());
    else if (state.hasReport)
      ImGui::TextDisabled("%dx%d, took %.1f s", state.report.width, state.report.height,
                          state.report.measureMs / 1000.0);
    if (state.hasReport)
      UiMap::value("accuracy size",
                   std::to_string(state.report.width) + "x" + std::to_string(state.report.height));
    else
      ImGui::TextDisabled("what each option costs in time, and what it buys");
  }
  UiMap::value("accuracy state", state.measuring ? "measuring" : state.hasReport ? "done" : "idle");
  UiMap::value("accuracy status", state.status);
}

void choiceTable(const AccuracyPanelState& state, const Settings& settings, AccuracyPanelAction& action) {
  const ImU32 highlight = ImGui::GetColorU32(ImVec4(0.85f, 0.65f, 0.15f, 0.35f));
  if (!ImGui::BeginTable("accuracy", 4,
                         ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                             ImGuiTableFlags_BordersOuterH | ImGuiTableFlags_SizingFixedFit))
    return;
  ImGui::TableSetupColumn("choice");
  ImGui::TableSetupColumn("error (average / worst)");
  ImGui::TableSetupColumn("exact surface");
  ImGui::TableSetupColumn("time (ms)");
  ImGui::TableHeadersRow();
  for (const AccuracyOptionReport& o : state.report.options) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextDisabled("%s%s", accuracyOptionLabel(o.option), o.inUse ? "" : " (not in use)");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("error against %s\ntime: %s", measuredAgainst(o).c_str(),
                        timeCovers(o.option).c_str());
    for (const AccuracyChoice& c : o.choices) {
      const bool current = isCurrentChoice(o.option, c.name, settings);
      ImGui::TableNextRow();
      if (current) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, highlight);
      ImGui::TableNextColumn();
      const std::string label = choiceLabel(o.option, c.name) + (c.note.empty() ? "" : " (" + c.note + ")");
      ImGui::PushID(&c);
      if (ImGui::Selectable(label.c_str(), current) && !current) {
        action.apply = true;
        action.settings = applyChoice(settings, o.option, c);
      }
      ImGui::PopID();
      // The cells as `lightlab-render --accuracy` reports them: "error", then "pixel_error" (the
      // picture against the exact surface's, where the scene has one).
      const std::string key = std::string("accuracy ") + toString(o.option) + " " + c.name;
      ImGui::TableNextColumn();
      const std::string error = formatAccuracyError(c.error, o.errorUnit);
      ImGui::TextUnformatted(error.c_str());
      UiMap::value((key + " error").c_str(), error);
      ImGui::TableNextColumn();
      if (c.pixelError.measured) {
        const std::string exact = formatAccuracyError(c.pixelError, "/255");
        ImGui::TextUnformatted(exact.c_str());
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip(o.option == AccuracyOption::Msaa
                                ? "against the exact picture of the surface, over the outline: on a coarse "
                                  "mesh mostly its facets, which no edge smoothing removes"
                                : "against the exact picture of the surface, away from the outline");
        UiMap::value((key + " exact").c_str(), exact);
      }
      ImGui::TableNextColumn();
      std::string t = formatMs(c.costMs);
      if (c.costMaxMs > c.costMinMs && c.costMinMs > 0.0)
        t += "  (" + formatMs(c.costMinMs) + " - " + formatMs(c.costMaxMs) + ")";
      ImGui::TextUnformatted(t.c_str());
    }
  }
  ImGui::EndTable();
}

}  // namespace

AccuracyPanelAction accuracyContents(AccuracyPanelState& state, const Settings& settings) {
  AccuracyPanelAction action;
  measureRow(state, action);
  if (!state.hasReport) return action;
  if (state.stale)
    ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.4f, 1.0f),
                       "Stale: the scene or settings changed since. Measure again.");
  UiMap::value("accuracy stale", state.stale ? "1" : "0");

  if (!state.axisChosen) state.axis = defaultPlotAxis(state.report);
  ImGui::TextUnformatted("error:");
  ImGui::SameLine();
  if (ImGui::RadioButton("in the picture (1/255)", state.axis == PlotAxis::Pixels)) {
    state.axis = PlotAxis::Pixels;
    state.axisChosen = true;
  }
  ImGui::SameLine();
  if (ImGui::RadioButton("in the normals (degrees)", state.axis == PlotAxis::Degrees)) {
    state.axis = PlotAxis::Degrees;
    state.axisChosen = true;
  }
  UiMap::item("accuracy axis degrees");
  const std::vector<PlotPoint> points = plotPoints(state.report, state.axis, settings);
  const int clicked = paretoPlot(state.report, points, state.axis, 230.0f);
  ImGui::TextDisabled(
      "time per frame or rebuild, log scale; filled points are on the front (nothing beats them)");
  if (clicked >= 0) {
    const PlotPoint& p = points[std::size_t(clicked)];
    const AccuracyOptionReport& o = state.report.options[p.option];
    action.settings = applyChoice(settings, o.option, o.choices[p.choice]);
    action.apply = !(action.settings == settings);
  }
  choiceTable(state, settings, action);
  ImGui::TextDisabled("%s", state.report.glRenderer.c_str());
  return action;
}

}  // namespace lightlab

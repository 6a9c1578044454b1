#include "accuracy_panel.hpp"

#include <imgui.h>

#include <cmath>
#include <cstdio>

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

std::string formatCost(double ms) {
  char buf[32];
  if (!std::isfinite(ms) || ms < 0.0)
    std::snprintf(buf, sizeof buf, "?");
  else if (ms >= 0.1)
    std::snprintf(buf, sizeof buf, "%.2f ms", ms);
  else if (ms >= 1e-4)
    std::snprintf(buf, sizeof buf, "%.1f us", ms * 1e3);
  else
    std::snprintf(buf, sizeof buf, "%.1f ns", ms * 1e6);
  return buf;
}

const char* accuracyOptionLabel(AccuracyOption option) {
  switch (option) {
    case AccuracyOption::Weighting:
      return "normal weighting";
    case AccuracyOption::Weld:
      return "weld";
    case AccuracyOption::Shading:
      return "shading";
    case AccuracyOption::Msaa:
      return "MSAA";
    case AccuracyOption::NormalMatrix:
      return "normal matrix";
  }
  return "?";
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
      return choice == std::to_string(settings.output.msaa <= 1 ? 0 : settings.output.msaa);
    case AccuracyOption::NormalMatrix:
      return choice == toString(settings.normalMatrix);
  }
  return false;
}

bool accuracyContents(const AccuracyPanelState& state, const Settings& settings) {
  bool clicked = false;
  ImGui::BeginDisabled(state.measuring);
  clicked = ImGui::Button("Measure");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (state.measuring) {
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "measuring...");
  } else if (state.hasReport) {
    ImGui::TextDisabled("%dx%d, took %.0f ms", state.report.width, state.report.height,
                        state.report.measureMs);
  } else {
    ImGui::TextDisabled("error and cost of each option, for this scene");
  }
  if (!state.hasReport) return clicked;
  if (state.stale)
    ImGui::TextColored(ImVec4(1.0f, 0.6f, 0.4f, 1.0f), "The scene or settings changed: measure again.");

  const ImU32 highlight = ImGui::GetColorU32(ImVec4(0.85f, 0.65f, 0.15f, 0.35f));
  const ImVec4 currentText(1.0f, 0.9f, 0.5f, 1.0f);
  if (ImGui::BeginTable("accuracy", 4,
                        ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                            ImGuiTableFlags_BordersOuterH | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("option");
    ImGui::TableSetupColumn("choice");
    ImGui::TableSetupColumn("error (mean / max)");
    ImGui::TableSetupColumn("cost");
    ImGui::TableHeadersRow();
    for (const AccuracyOptionReport& o : state.report.options) {
      for (std::size_t i = 0; i < o.choices.size(); ++i) {
        const AccuracyChoice& c = o.choices[i];
        const bool current = isCurrentChoice(o.option, c.name, settings);
        ImGui::TableNextRow();
        if (current) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, highlight);
        ImGui::TableNextColumn();
        if (i == 0) {
          if (o.inUse)
            ImGui::TextUnformatted(accuracyOptionLabel(o.option));
          else
            ImGui::TextDisabled("%s (unused)", accuracyOptionLabel(o.option));
          if (ImGui::IsItemHovered())
            ImGui::SetTooltip("error against: %s\ncost: %s%s", o.reference.c_str(), o.cost.c_str(),
                              o.inUse ? "" : "\nnot in use: the current normal mode does not smooth");
        }
        ImGui::TableNextColumn();
        std::string name = c.name;
        if (c.reference) name += " (ref)";
        if (!c.note.empty()) name += " (" + c.note + ")";
        if (current)
          ImGui::TextColored(currentText, "> %s", name.c_str());
        else
          ImGui::Text("  %s", name.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(formatAccuracyError(c.error, o.errorUnit).c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(formatCost(c.costMs).c_str());
      }
    }
    ImGui::EndTable();
  }
  if (ImGui::TreeNode("Measured against")) {
    for (const AccuracyOptionReport& o : state.report.options) {
      ImGui::BulletText("%s", accuracyOptionLabel(o.option));
      ImGui::Indent();
      ImGui::TextWrapped("error: %s", o.reference.c_str());
      ImGui::TextWrapped("cost: %s", o.cost.c_str());
      ImGui::Unindent();
    }
    ImGui::TextWrapped("%s", state.report.glRenderer.c_str());
    ImGui::TreePop();
  }
  return clicked;
}

}  // namespace lightlab

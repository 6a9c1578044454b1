// No two widgets of one ImGui window share an ID. ImGui derives an ID from the label (the whole label,
// or what follows "###"), and two widgets with one ID fight over clicks: the Normals combo never
// opened because the "Normals" section header above it had its ID. ImGui 1.86 has no run-time check,
// so this reads the labels out of the sources that lay each window out.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "settings.hpp"
#include "settings_schema.hpp"

namespace lightlab {
namespace {

std::string readSource(const std::string& relative) {
  std::ifstream in(std::string(LIGHTLAB_SOURCE_DIR) + "/" + relative);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The body of the function whose definition starts with `signature`, braces matched.
std::string body(const std::string& source, const std::string& signature) {
  const std::size_t at = source.find(signature);
  if (at == std::string::npos) return {};
  const std::size_t open = source.find('{', at);
  int depth = 0;
  for (std::size_t i = open; i < source.size(); ++i) {
    if (source[i] == '"') {  // skip string literals
      for (++i; i < source.size() && source[i] != '"'; ++i)
        if (source[i] == '\\') ++i;
    } else if (source[i] == '{') {
      ++depth;
    } else if (source[i] == '}' && --depth == 0) {
      return source.substr(open, i - open + 1);
    }
  }
  return {};
}

// The labels of the widgets the code creates, as ImGui hashes them.
std::vector<std::string> widgetIds(const std::string& code) {
  static const std::regex call(
      R"re((?:ImGui::(?:Button|Checkbox|CollapsingHeader|DragFloat|DragInt|SliderFloat|SliderInt|ColorEdit3|)re"
      R"re(ColorEdit4|InputFloat|InputInt|InputInt2|InputText|RadioButton|BeginCombo|Combo|InvisibleButton|)re"
      R"re(SmallButton|BeginListBox|TreeNode)|enumCombo|lightSphereWidget)\(\s*"((?:[^"\\]|\\.)*)")re");
  static const std::regex idArray(R"re(ids\[\d+\]\s*=\s*\{([^}]*)\})re");
  static const std::regex literal(R"re("((?:[^"\\]|\\.)*)")re");
  std::vector<std::string> labels;
  for (std::sregex_iterator it(code.begin(), code.end(), call), end; it != end; ++it)
    labels.push_back((*it)[1]);
  for (std::sregex_iterator it(code.begin(), code.end(), idArray), end; it != end; ++it) {
    const std::string list = (*it)[1];
    for (std::sregex_iterator l(list.begin(), list.end(), literal); l != end; ++l) labels.push_back((*l)[1]);
  }
  // The settings' controls (setting_controls.hpp) take their labels from the schema's rows: the row's
  // label, and an ID suffix where one is given.
  static const std::regex setting(
      R"re(setting(?:Slider|Checkbox|Colour|Combo|Radios)(?:<\w+>)?\(\s*\w+,\s*"([^"]+)"(?:,\s*"([^"]*)")?)re");
  for (std::sregex_iterator it(code.begin(), code.end(), setting), end; it != end; ++it)
    labels.push_back(std::string(settingField((*it)[1]).ui.label) + std::string((*it)[2]));
  if (code.find("msaaCombo(") != std::string::npos) labels.emplace_back(settingField("output.msaa").ui.label);
  std::vector<std::string> ids;
  for (const std::string& label : labels) {
    const std::size_t hashes = label.find("###");
    ids.push_back(hashes == std::string::npos ? label : label.substr(hashes));
  }
  return ids;
}

// The IDs used more than once, with their counts.
std::map<std::string, int> duplicates(const std::vector<std::string>& ids) {
  std::map<std::string, int> count, repeated;
  for (const std::string& id : ids) ++count[id];
  for (const auto& [id, n] : count)
    if (n > 1) repeated[id] = n;
  return repeated;
}

std::string describe(const std::map<std::string, int>& repeated) {
  std::string s;
  for (const auto& [id, n] : repeated) s += "\"" + id + "\" x" + std::to_string(n) + " ";
  return s;
}

TEST(WidgetIds, TheSidebarsWidgetsAllHaveTheirOwnIds) {
  // The sidebar window: its section headers (the editor) and the panels they open, all in one ID scope.
  const std::string panels = readSource("ui/panels.cpp");
  const std::string app = readSource("app/editor_app.cpp");
  const std::string sidebar = body(app, "void Editor::sidebar()");
  ASSERT_FALSE(sidebar.empty());
  std::vector<std::string> ids = widgetIds(sidebar);
  // The panels the sections open, and the panes' own sections (lessons with the split view's controls).
  const std::string lessons = readSource("app/lessons_pane.cpp"), split = readSource("app/split_pane.cpp");
  const std::pair<const std::string*, const char*> parts[] = {{&panels, "bool lightPanel("},
                                                              {&panels, "bool normalsPanel("},
                                                              {&panels, "bool shadingPanel("},
                                                              {&lessons, "void LessonsPane::section("},
                                                              {&split, "void SplitPane::section()"}};
  for (const auto& [source, part] : parts) {
    const std::string code = body(*source, part);
    ASSERT_FALSE(code.empty()) << part;
    const std::vector<std::string> more = widgetIds(code);
    ASSERT_FALSE(more.empty()) << part;
    ids.insert(ids.end(), more.begin(), more.end());
  }
  // The shading radio buttons take their labels from the enum's table.
  for (const EnumName<Shading>& row : enumNames(Shading{})) ids.emplace_back(row.label);
  EXPECT_GE(ids.size(), 25u);  // the scan finds the widgets it checks
  EXPECT_TRUE(duplicates(ids).empty()) << describe(duplicates(ids));
}

TEST(WidgetIds, EachDialogsWidgetsHaveTheirOwnIds) {
  const std::string dialogs = readSource("ui/dialogs.cpp");
  const std::string browser = readSource("ui/file_browser.cpp");
  // A path dialog's window holds its file browser's widgets too.
  std::string pathDialog = body(dialogs, "bool PathDialog::draw(");
  for (const char* part :
       {"void FileBrowser::topRow(", "bool FileBrowser::entries(", "bool FileBrowser::draw("}) {
    ASSERT_FALSE(body(browser, part).empty()) << part;
    pathDialog += body(browser, part);
  }
  for (const std::string& code : {pathDialog, body(dialogs, "bool screenshotDialog(")}) {
    const char* window = code == pathDialog ? "PathDialog" : "screenshotDialog";
    const std::vector<std::string> ids = widgetIds(code);
    EXPECT_GE(ids.size(), 2u) << window;
    EXPECT_TRUE(duplicates(ids).empty()) << window << ": " << describe(duplicates(ids));
  }
}

TEST(WidgetIds, TheScanSeesACollisionAndWhatHashesHide) {
  EXPECT_EQ(
      describe(duplicates(widgetIds(
          R"(ImGui::CollapsingHeader("Normals"); enumCombo("Normals", m, a, b); ImGui::Button("A##1");)"))),
      "\"Normals\" x2 ");
  // "##" keeps the whole label in the ID; "###" keeps only what follows it.
  EXPECT_TRUE(duplicates(widgetIds(R"(ImGui::Button("A##1"); ImGui::Button("A##2");)")).empty());
  // A control built from a schema row is seen by the row's label.
  EXPECT_EQ(
      describe(duplicates(widgetIds(
          R"(ImGui::CollapsingHeader("Normals"); settingCombo<NormalMode>(settings, "normals.mode");)"))),
      "\"Normals\" x2 ");
  EXPECT_TRUE(duplicates(widgetIds(R"(ImGui::CollapsingHeader("Normals");
      settingCombo<NormalMode>(settings, "normals.mode", "##mode");)"))
                  .empty());
  EXPECT_EQ(duplicates(widgetIds(R"(ImGui::Button("A###x"); ImGui::Checkbox("B###x", &b);)")).size(), 1u);
}

}  // namespace
}  // namespace lightlab

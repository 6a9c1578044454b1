#include "commands.hpp"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "arcball.hpp"
#include "builtin_models.hpp"
#include "orbit_camera.hpp"
#include "setting_controls.hpp"
#include "ui_map.hpp"

namespace lightlab {

namespace {

using Ctx = CommandContext;

void stepLight(Ctx& c, int mods, float azimuth, float elevation) {
  DirectionalLight& light = c.settings.light;
  AzimuthElevation a = toAzimuthElevation(light.direction, c.light.azimuthDeg);
  const float step = (mods & kModShift) ? 1.0f : 15.0f;  // Shift: fine steps
  a.azimuthDeg += azimuth * step;
  a.elevationDeg = std::clamp(a.elevationDeg + elevation * step, -90.0f, 90.0f);
  light.direction = fromAzimuthElevation(a);
  c.light.azimuthDeg = a.azimuthDeg;
}

// The intensity keys step by the schema's step within its soft range, as the sliders do.
void stepAmbient(Ctx& c, int direction) {
  stepSetting(c.settings, "light.ambientIntensity", direction);
}

void stepDiffuse(Ctx& c, int direction) {
  stepSetting(c.settings, "light.diffuseIntensity", direction);
}

void toggleNormals(Ctx& c) {
  NormalMode& m = c.settings.normals.mode;
  m = m == NormalMode::Face ? NormalMode::Vertex : NormalMode::Face;
}

void toggleShading(Ctx& c) {
  Shading& s = c.settings.shading;
  s = s == Shading::Fragment ? Shading::Vertex : Shading::Fragment;
}

void closeAll(Ctx& c) {
  c.host.closeDialogs();
  c.windows.screenshotOptions = false;
}

// The table, one command a row, left unwrapped so that it reads as a table (and is over 80 lines
// for that reason). Order is menu order; the key-only commands (menu nullptr) follow in help order.
// ACT wraps a statement as a command's action.
// clang-format off
#define ACT(statement) [](Ctx& c, int mods) { (void)c; (void)mods; statement; }
// Long function: the table itself, a row per command.
std::vector<Command> makeCommands() {
  constexpr int C = kModCtrl, S = kModShift;
  constexpr KeyChord no{};
  constexpr bool sep = true, rep = true;
  return {
    {"open",               "Open model...",          {{kKeyO, C}, no},     "File", false, false,
     ACT(c.host.openModelDialog()), nullptr, nullptr},
    {"load-setup",         "Load light setup...",    {{kKeyL, C}, no},     "File", sep,   false,
     ACT(c.host.loadSetupDialog()), nullptr, nullptr},
    {"save-setup",         "Save light setup",       {{kKeyS, C}, no},     "File", false, false,
     ACT(c.host.saveSetup()), nullptr, nullptr},
    {"save-setup-as",      "Save light setup as...", {{kKeyS, C | S}, no}, "File", false, false,
     ACT(c.host.saveSetupAs()), nullptr, nullptr},
    {"export",             "Export glTF...",         {{kKeyE, C}, no},     "File", false, false,
     ACT(c.host.exportDialog()), nullptr, nullptr},
    {"screenshot",         "Screenshot",             {{kKeyF12, 0}, no},   "File", sep,   false,
     ACT(c.host.screenshot()), nullptr, nullptr},
    {"screenshot-options", "Screenshot options...",  {{kKeyF12, C}, no},   "File", false, false,
     ACT(c.windows.screenshotOptions = true), nullptr, nullptr},
    {"quit",               "Quit",                   {{kKeyQ, C}, no},     "File", sep,   false,
     ACT(c.host.quit()), nullptr, nullptr},
    {"undo",               "Undo",                   {{kKeyZ, C}, no},     "Edit", false, rep,
     ACT(c.host.undo()), nullptr, [](const Ctx& c) { return c.host.canUndo(); }},
    {"redo",               "Redo",                   {{kKeyZ, C | S}, {kKeyY, C}}, "Edit", false, rep,
     ACT(c.host.redo()), nullptr, [](const Ctx& c) { return c.host.canRedo(); }},
    {"reset-light",        "Reset light",            {no, no},             "Edit", sep,   false,
     ACT(c.settings.light = DirectionalLight{}), nullptr, nullptr},
    {"frame",              "Frame model",            {{kKeyF, 0}, no},     "View", false, false,
     ACT(c.host.frameModel()), nullptr, nullptr},
    {"reset-camera",       "Reset camera",           {no, no},             "View", false, false,
     ACT(c.host.resetCamera()), nullptr, nullptr},
    {"view-front",         "Front view (from +Z)",   {{kKeyKp1, 0}, no},   "View", sep,   false,
     ACT(c.host.viewFrom(0.0f, 0.0f)), nullptr, nullptr},
    {"view-back",          "Back view (from -Z)",    {{kKeyKp1, C}, no},   "View", false, false,
     ACT(c.host.viewFrom(180.0f, 0.0f)), nullptr, nullptr},
    {"view-right",         "Right view (from +X)",   {{kKeyKp3, 0}, no},   "View", false, false,
     ACT(c.host.viewFrom(90.0f, 0.0f)), nullptr, nullptr},
    {"view-left",          "Left view (from -X)",    {{kKeyKp3, C}, no},   "View", false, false,
     ACT(c.host.viewFrom(-90.0f, 0.0f)), nullptr, nullptr},
    {"view-top",           "Top view (from +Y)",     {{kKeyKp7, 0}, no},   "View", false, false,
     ACT(c.host.viewFrom(0.0f, OrbitCamera::kMaxPitchDeg)), nullptr, nullptr},
    {"view-bottom",        "Bottom view (from -Y)",  {{kKeyKp7, C}, no},   "View", false, false,
     ACT(c.host.viewFrom(0.0f, -OrbitCamera::kMaxPitchDeg)), nullptr, nullptr},
    {"ui-larger",          "Larger UI",              {{kKeyEqual, C}, {kKeyKpAdd, C}}, "View", sep, rep,
     ACT(c.host.stepUiScale(1)), nullptr, nullptr},
    {"ui-smaller",         "Smaller UI",             {{kKeyMinus, C}, {kKeyKpSubtract, C}}, "View", false, rep,
     ACT(c.host.stepUiScale(-1)), nullptr, nullptr},
    {"ui-reset",           "Reset UI scale", {{kKey0, C}, {kKeyKp0, C}}, "View", false, false,
     ACT(c.host.stepUiScale(0)), nullptr, nullptr},
    {"probe",              "Pixel probe",            {{kKeyP, 0}, no},     "View", false, false,
     ACT(c.windows.probe = !c.windows.probe), [](const Ctx& c) { return c.windows.probe; }, nullptr},
    {"accuracy",           "Accuracy & cost",        {no, no},             "View", false, false,
     ACT(c.windows.accuracy = !c.windows.accuracy), [](const Ctx& c) { return c.windows.accuracy; }, nullptr},
    {"error-map",          "Error map view",         {no, no},             "View", false, false,
     ACT(c.windows.errorMap = !c.windows.errorMap), [](const Ctx& c) { return c.windows.errorMap; }, nullptr},
    {"help",               "Keys and mouse",         {{kKeyH, 0}, {kKeyF1, 0}}, "Help", false, false,
     ACT(c.windows.help = !c.windows.help), [](const Ctx& c) { return c.windows.help; }, nullptr},

    {"ambient-up",    "ambient +0.05",                          {{kKeyA, 0}, no},     nullptr, false, rep,
     ACT(stepAmbient(c, 1)), nullptr, nullptr},
    {"ambient-down",  "ambient -0.05",                          {{kKeyS, 0}, no},     nullptr, false, rep,
     ACT(stepAmbient(c, -1)), nullptr, nullptr},
    {"diffuse-up",    "diffuse +0.05",                          {{kKeyZ, 0}, no},     nullptr, false, rep,
     ACT(stepDiffuse(c, 1)), nullptr, nullptr},
    {"diffuse-down",  "diffuse -0.05",                          {{kKeyX, 0}, no},     nullptr, false, rep,
     ACT(stepDiffuse(c, -1)), nullptr, nullptr},
    {"light-left",    "light comes from: azimuth -15 deg (Shift: 1)", {{kKeyLeft, 0}, no},  nullptr, false, rep,
     ACT(stepLight(c, mods, -1.0f, 0.0f)), nullptr, nullptr},
    {"light-right",   "light comes from: azimuth +15 deg (Shift: 1)", {{kKeyRight, 0}, no}, nullptr, false, rep,
     ACT(stepLight(c, mods, 1.0f, 0.0f)), nullptr, nullptr},
    {"light-up",      "light comes from: elevation +15 deg (Shift: 1)", {{kKeyUp, 0}, no},    nullptr, false, rep,
     ACT(stepLight(c, mods, 0.0f, 1.0f)), nullptr, nullptr},
    {"light-down",    "light comes from: elevation -15 deg (Shift: 1)", {{kKeyDown, 0}, no},  nullptr, false, rep,
     ACT(stepLight(c, mods, 0.0f, -1.0f)), nullptr, nullptr},
    {"normals",       "face / vertex normals",                  {{kKeyN, 0}, no},     nullptr, false, false,
     ACT(toggleNormals(c)), nullptr, nullptr},
    {"shading",       "shading per fragment / per vertex",      {{kKeyG, 0}, no},     nullptr, false, false,
     ACT(toggleShading(c)), nullptr, nullptr},
    {"arrows",        "normal arrows on / off",                 {{kKeyW, 0}, no},     nullptr, false, false,
     ACT(c.settings.arrows.show = !c.settings.arrows.show), nullptr, nullptr},
    {"view-next",     "next view mode",                         {{kKeyV, 0}, no},     nullptr, false, false,
     ACT(c.settings.view = ViewMode((int(c.settings.view) + 1) % 5)), nullptr, nullptr},
    {"view-combined", "view: combined",                         {{kKey1, 0}, no},     nullptr, false, false,
     ACT(c.settings.view = ViewMode::Combined), nullptr, nullptr},
    {"view-ambient",  "view: ambient",                          {{kKey2, 0}, no},     nullptr, false, false,
     ACT(c.settings.view = ViewMode::Ambient), nullptr, nullptr},
    {"view-diffuse",  "view: diffuse",                          {{kKey3, 0}, no},     nullptr, false, false,
     ACT(c.settings.view = ViewMode::Diffuse), nullptr, nullptr},
    {"view-cosine",   "view: cosine",                           {{kKey4, 0}, no},     nullptr, false, false,
     ACT(c.settings.view = ViewMode::Cosine), nullptr, nullptr},
    {"view-normals",  "view: normals",                          {{kKey5, 0}, no},     nullptr, false, false,
     ACT(c.settings.view = ViewMode::Normals), nullptr, nullptr},
    {"follow-camera", "light follows camera",                   {{kKeyL, 0}, no},     nullptr, false, false,
     ACT(c.light.followCamera = !c.light.followCamera), nullptr, nullptr},
    {"close-dialogs", "close the dialogs",                      {{kKeyEscape, 0}, no}, nullptr, false, false,
     ACT(closeAll(c)), nullptr, nullptr},
  };
}
#undef ACT
// clang-format on

std::string keyName(int key) {
  if (key >= kKeyA && key <= kKeyA + 25) return std::string(1, char('A' + key - kKeyA));
  if (key >= kKey0 && key <= kKey0 + 9) return std::string(1, char('0' + key - kKey0));
  if (key >= kKeyKp0 && key <= kKeyKp0 + 9) return "Numpad " + std::string(1, char('0' + key - kKeyKp0));
  switch (key) {
    case kKeyEqual:
      return "=";
    case kKeyMinus:
      return "-";
    case kKeyKpAdd:
      return "Numpad +";
    case kKeyKpSubtract:
      return "Numpad -";
    case kKeyEscape:
      return "Esc";
    case kKeyRight:
      return "Right";
    case kKeyLeft:
      return "Left";
    case kKeyDown:
      return "Down";
    case kKeyUp:
      return "Up";
    case kKeyF1:
      return "F1";
    case kKeyF12:
      return "F12";
    default:
      return "?";
  }
}

}  // namespace

const std::vector<Command>& commands() {
  static const std::vector<Command> table = makeCommands();
  return table;
}

const Command* commandForKey(int key, int mods, bool repeat) {
  mods &= kModCtrl | kModShift;  // Alt and the locks change nothing
  const Command* loose = nullptr;
  for (const Command& c : commands()) {
    for (const KeyChord& k : c.keys) {
      if (k.key == 0 || k.key != key) continue;
      if (k.mods == mods) return !repeat || c.repeats ? &c : nullptr;
      if (!loose && k.mods == (mods & ~kModShift)) loose = &c;
    }
  }
  return loose && (!repeat || loose->repeats) ? loose : nullptr;
}

const Command* dispatchKey(CommandContext& context, const InputEvent& event) {
  if (event.kind != InputEvent::Key || event.action == InputAction::Release) return nullptr;
  const Command* c = commandForKey(event.key, event.mods, event.action == InputAction::Repeat);
  if (c) c->action(context, event.mods);
  return c;
}

std::string chordText(const KeyChord& chord) {
  std::string s;
  if (chord.mods & kModCtrl) s += "Ctrl+";
  if (chord.mods & kModShift) s += "Shift+";
  return s + keyName(chord.key);
}

std::string keysText(const Command& command) {
  std::string s;
  for (const KeyChord& k : command.keys)
    if (k.key != 0) s += (s.empty() ? "" : " or ") + chordText(k);
  return s;
}

std::vector<HelpRow> helpRows() {
  std::vector<HelpRow> rows = {
      {"Left drag", "orbit the camera"},
      {"Right / middle drag", "pan"},
      {"Wheel", "zoom"},
      {"Double-click model", "orbit around that point"},
      {"Drag the sun", "move where the light comes from (arcball); past the rim = behind"},
      {"Ctrl + left drag", "move the sun from anywhere (the arrow: where the light travels)"},
      {"Shift while turning", "snap to 15 degrees"},
  };
  for (const Command& c : commands()) {
    const std::string keys = keysText(c);
    if (keys.empty()) continue;
    std::string does = c.label;
    if (c.menu) {  // menu labels are capitalized and end in "..."; help rows read as phrases
      does[0] = char(std::tolower(static_cast<unsigned char>(does[0])));
      if (does.size() > 3 && does.compare(does.size() - 3, 3, "...") == 0) does.resize(does.size() - 3);
    }
    rows.push_back({keys, does});
  }
  return rows;
}

const std::vector<const char*>& menuNames() {
  static const std::vector<const char*> names = {"File", "Edit", "View", "Help"};
  return names;
}

std::vector<const Command*> menuCommands(const std::string& menu) {
  std::vector<const Command*> list;
  for (const Command& c : commands())
    if (c.menu && menu == c.menu) list.push_back(&c);
  return list;
}

float commandMenuBar(CommandContext& context, const std::string& rightLabel) {
  if (!ImGui::BeginMainMenuBar()) return 0.0f;
  const float height = ImGui::GetWindowSize().y;
  for (const char* menu : menuNames()) {
    if (!ImGui::BeginMenu(menu)) {
      UiMap::item(menu);  // shut: ImGui's last item is the menu's title
      continue;
    }
    for (const Command* c : menuCommands(menu)) {
      if (c->separatorBefore) ImGui::Separator();
      const std::string shortcut = c->keys[0].key ? chordText(c->keys[0]) : std::string();
      const bool checked = c->checked && c->checked(context);
      const bool enabled = !c->enabled || c->enabled(context);
      if (ImGui::MenuItem(c->label, shortcut.empty() ? nullptr : shortcut.c_str(), checked, enabled))
        c->action(context, 0);
      UiMap::item((std::string("menu:") + c->id).c_str());
      if (std::string(c->id) == "open") {  // the two lists that are data, not commands
        const std::vector<std::string> recent = context.host.recentFiles();
        if (ImGui::BeginMenu("Open recent", !recent.empty())) {
          for (const std::string& r : recent)
            if (ImGui::MenuItem(r.c_str())) context.host.openModel(r);
          ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("Built-in")) {
          for (const std::string& name : builtinNames())
            if (ImGui::MenuItem(name.c_str())) context.host.openModel("builtin:" + name);
          ImGui::EndMenu();
        }
      }
    }
    ImGui::EndMenu();
  }
  if (!rightLabel.empty()) {
    ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(rightLabel.c_str()).x - 12.0f);
    ImGui::TextDisabled("%s", rightLabel.c_str());
  }
  ImGui::EndMainMenuBar();
  return height;
}

void helpWindow(bool* open) {
  if (!*open) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + vp->Size.x * 0.35f, vp->Pos.y + vp->Size.y * 0.5f),
                          ImGuiCond_FirstUseEver, ImVec2(0.5f, 0.5f));
  // In lines of the current font and within the window, so it reads the same at every UI scale.
  const float em = ImGui::GetFontSize();
  ImGui::SetNextWindowSize(ImVec2(std::min(44.0f * em, vp->WorkSize.x - 2.0f * em),
                                  std::min(44.0f * em, vp->WorkSize.y - 2.0f * em)),
                           ImGuiCond_Appearing);
  if (!ImGui::Begin("Help", open, ImGuiWindowFlags_NoSavedSettings)) {
    ImGui::End();
    return;
  }
  const std::vector<HelpRow> rows = helpRows();
  float keysWidth = 0.0f;  // the key column as wide as its widest entry: no key is ever cut
  for (const HelpRow& r : rows) keysWidth = std::max(keysWidth, ImGui::CalcTextSize(r.keys.c_str()).x);
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("Key", ImGuiTableColumnFlags_WidthFixed, keysWidth);
    ImGui::TableSetupColumn("Does");
    for (const HelpRow& r : rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.keys.c_str());
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", r.does.c_str());  // wrapped, not cut, in a narrow window
    }
    ImGui::EndTable();
  }
  ImGui::Separator();
  ImGui::TextWrapped(
      "Drop a .gltf/.glb on the window to open it, or a .json / LightLab .png to load its "
      "light setup. Keys act when the mouse is not typing in a field.");
  ImGui::End();
}

}  // namespace lightlab

#pragma once
// The editor's controls for the settings, built from their schema rows (settings_schema.hpp): each
// takes its label, soft range, format and key step from the row at `path`, so the panels, the hotkeys
// and the schema agree. ImGui only, no GL calls.
#include "settings.hpp"
#include "settings_schema.hpp"

namespace lightlab {

/// A slider over the row's soft range. Ctrl+click types a value beyond it, which is kept within the
/// row's hard range. `format` overrides the row's (e.g. "off" at a sentinel value).
bool settingSlider(Settings& settings, const char* path, const char* format = nullptr);
/// A checkbox for a bool row.
bool settingCheckbox(Settings& settings, const char* path);
/// A colour editor for a colour row (the RGB of an RGBA one); `flags` are ImGuiColorEditFlags.
bool settingColour(Settings& settings, const char* path, int flags = 0);
/// A combo for an enum row, listing its table's labels (enum_names.hpp). `idSuffix` ("##mode") sets
/// the combo apart from another widget with the same label.
template <typename E>
bool settingCombo(Settings& settings, const char* path, const char* idSuffix = "");
/// The row's label, then a radio button per value of its enum's table, on one line.
template <typename E>
bool settingRadios(Settings& settings, const char* path);
/// A combo of the sample counts output.msaa lists ("off", "2x", ...), and the current count if a
/// settings file chose another the row accepts.
bool msaaCombo(Settings& settings);

/// `value` moved by `direction` (+1 or -1) times the row's key step: within the soft range, or where a
/// value typed beyond it already is (a step never pulls it back nor pushes it further out), within the
/// hard range, and rounded to 1e-4 so that repeated presses land on exact steps.
float stepSetting(const SettingField& row, float value, int direction);
/// Steps the float row at `path` in `settings` (the hotkeys).
void stepSetting(Settings& settings, const char* path, int direction);

/// "Ambient intensity (keys A / S: +/- 0.05). Ctrl+click to type a value." for the row's step.
std::string keyStepHelp(const char* what, const char* keys, const char* path);

}  // namespace lightlab

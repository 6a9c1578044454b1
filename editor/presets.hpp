#pragma once
// Lesson presets: ready-made setups (a model, the settings, optionally a split view, and a one-line
// explanation) embedded in the program from assets/presets/*.json. Pure: no ImGui, no GL.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "settings.hpp"
#include "split_view.hpp"

namespace lightlab {

/// One lesson: what to open and how to show it.
struct Preset {
  std::string id;           ///< the file's stem ("seed_demo")
  std::string name;         ///< the menu's label
  std::string explanation;  ///< one line, shown in the panel while the preset is in use
  std::string model;        ///< builtin:NAME, or asset:FILE for a model embedded beside the presets
  Settings settings;        ///< over Settings{}: a preset decides the whole look, the camera frames the model
  SplitMode splitMode = SplitMode::Off;
  SplitDifference splitDifference = SplitDifference::FaceVertex;
};

/// Reads one preset's JSON. Throws Error(source, reason) on a missing field, an unknown split name or
/// settings the reader refuses (settingsFromJson validates them).
Preset parsePreset(std::string_view json, const std::string& id);

/// Every embedded preset, in the menu's order (parsed once).
const std::vector<Preset>& lessonPresets();

/// The model a preset opens: `model` itself, or for asset:FILE the embedded file written into `dir`
/// (created if needed, rewritten only when it differs). Throws Error for an unknown asset or a failed write.
std::string presetModelSource(const Preset& preset, const std::filesystem::path& dir);

}  // namespace lightlab

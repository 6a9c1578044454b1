#pragma once
// The UI's scale: the monitor's content scale times the user's own factor (Ctrl+= / Ctrl+- / Ctrl+0),
// which is kept between runs in the editor's config folder. Pure logic; the window applies it.
#include <filesystem>

namespace lightlab {

/// The user's factors Ctrl+= and Ctrl+- step through.
inline constexpr float kUiScaleSteps[] = {0.5f,  0.625f, 0.75f, 0.875f, 1.0f, 1.125f,
                                          1.25f, 1.5f,   1.75f, 2.0f,   2.5f, 3.0f};
/// The font's size at scale 1 (ImGui's built-in ProggyClean is drawn for 13 pixels).
inline constexpr float kBaseFontPixels = 13.0f;

/// The step above (+1) or below (-1) `current` (from the nearest step; the ends stay), 1 for step 0.
float stepUiScale(float current, int step);
/// The font size for a monitor content scale and the user's factor: whole pixels, within [8, 96].
float uiFontPixels(float monitorScale, float userScale);

/// The user's factor from `file` ({"uiScale": F}); 1 when it is missing, unreadable or out of range.
float loadUiScale(const std::filesystem::path& file);
/// Writes the factor (atomically). False if it cannot be written; the editor carries on.
bool saveUiScale(const std::filesystem::path& file, float scale);

}  // namespace lightlab

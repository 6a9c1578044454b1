#pragma once
// lightlab-render's settings flags: one CLI11 option per settings-schema row that has a flag, parsed and
// checked as the row says, so the command line, the JSON and the help text name the same settings.
#include <CLI/CLI.hpp>
#include <utility>
#include <vector>

#include "settings.hpp"
#include "settings_schema.hpp"

namespace lightlab {

/// One option per schema row with a flag, filling `cli`; each paired with its row so the caller can
/// copy what was given onto the settings it starts from.
std::vector<std::pair<const SettingField*, CLI::Option*>> addSettingOptions(CLI::App& app, Settings& cli);

}  // namespace lightlab

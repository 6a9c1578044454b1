#pragma once
// The settings schema: one row per setting (JSON path, type, check, CLI flag, help, accessor, UI domain)
// that drives the JSON reader and writer, validation, lightlab-render's options and the editor's
// controls. Adding a setting is one row here plus its use. No CLI or UI library here: the program turns
// the rows into its options, the editor into its sliders, combos and key steps.
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "settings.hpp"

namespace lightlab {

/// A reference into a Settings, one alternative per value type.
template <typename T>
using FieldRef = std::function<T&(Settings&)>;

/// An enum field seen through its names (the same ones toString and fromString use).
struct EnumRef {
  std::vector<std::string> names;  ///< every accepted name, in the enum's order
  std::function<const char*(const Settings&)> name;
  std::function<bool(Settings&, const std::string&)> set;  ///< false for an unknown name
};

using FieldValue = std::variant<FieldRef<bool>, FieldRef<int>, FieldRef<float>, FieldRef<glm::vec3>,
                                FieldRef<glm::vec4>, EnumRef>;

/// What validation asks of a field; `min`/`max` are the bounds where the check has them.
enum class Check {
  None,
  Between,      ///< min <= v <= max
  Open,         ///< min < v < max
  Positive,     ///< finite and > 0
  Colour,       ///< finite, no component negative
  ColourAlpha,  ///< Colour, with alpha (w) at most 1
  Direction,    ///< finite and long enough to normalize
  Finite,       ///< every component finite
  OneOf,        ///< one of `allowed`
  Side,         ///< an output side, 1..max; the message gives the whole size
};

/// How the editor shows a setting. A slider spans the soft range [min, max], which lies inside the
/// row's hard range (SettingField::min/max, what validation accepts): dragging stays in the soft range,
/// Ctrl+click types any value the hard range allows. Its keys step by `step` within the soft range (a
/// value typed beyond it is kept, not pulled back). A OneOf row lists `choices`, a subset of what it
/// accepts, plus its current value when a file chose another.
struct UiDomain {
  const char* label = nullptr;   ///< the control's label; nullptr: the editor has no control for it
  double min = 0.0, max = 0.0;   ///< the soft range, for sliders
  double step = 0.0;             ///< what a key press adds or takes; 0: no key steps it
  const char* format = nullptr;  ///< printf format of a slider's value: "%.3f", "%.0f deg"
  bool logarithmic = false;      ///< the slider moves in ratios, not in steps
  std::vector<int> choices;      ///< OneOf rows: the values the editor lists
};

/// One setting. Built with the chained setters below so a row reads as one expression.
struct SettingField {
  std::string path;  ///< dotted JSON path: "light.ambientIntensity"
  FieldValue value;
  Check check = Check::None;
  double min = 0.0, max = 0.0;
  std::vector<int> allowed;
  const char* unit = "";                      ///< after the bounds in messages and help: "degrees"
  const char* flag = nullptr;                 ///< lightlab-render's option, or none
  const char* help = "";                      ///< the option's help, without its range and default
  const char* typeName = nullptr;             ///< the option's value shape for vectors: "X,Y,Z", "R,G,B[,A]"
  const char* defaultNote = nullptr;          ///< overrides the default shown in help ("" shows none)
  std::function<void(Settings&)> alsoOnFlag;  ///< what giving the option also sets
  bool writtenWhenDefault = true;             ///< false: the JSON leaves it out at its default
  UiDomain ui;                                ///< how the editor shows it

  SettingField(std::string p, FieldValue v) : path(std::move(p)), value(std::move(v)) {}
  SettingField& between(double lo, double hi, const char* u = "") {
    return bounds(Check::Between, lo, hi, u);
  }
  SettingField& open(double lo, double hi, const char* u = "") { return bounds(Check::Open, lo, hi, u); }
  SettingField& checked(Check c) {
    check = c;
    return *this;
  }
  SettingField& oneOf(std::vector<int> values) {
    check = Check::OneOf;
    allowed = std::move(values);
    return *this;
  }
  SettingField& side(int largest) { return bounds(Check::Side, 1, largest, ""); }
  SettingField& cli(const char* f, const char* h, const char* type = nullptr) {
    flag = f;
    help = h;
    typeName = type;
    return *this;
  }
  SettingField& shownDefault(const char* note) {
    defaultNote = note;
    return *this;
  }
  SettingField& alsoSets(std::function<void(Settings&)> f) {
    alsoOnFlag = std::move(f);
    return *this;
  }
  SettingField& omittedWhenDefault() {
    writtenWhenDefault = false;
    return *this;
  }
  /// A control without a range: checkbox, colour, combo or radio buttons.
  SettingField& control(const char* label) {
    ui.label = label;
    return *this;
  }
  /// A slider over the soft range [lo, hi].
  SettingField& slider(const char* label, double lo, double hi, const char* format,
                       bool logarithmic = false) {
    ui.label = label;
    ui.min = lo;
    ui.max = hi;
    ui.format = format;
    ui.logarithmic = logarithmic;
    return *this;
  }
  SettingField& keyStep(double step) {
    ui.step = step;
    return *this;
  }
  /// A combo of `values` (OneOf rows).
  SettingField& listed(const char* label, std::vector<int> values) {
    ui.label = label;
    ui.choices = std::move(values);
    return *this;
  }

 private:
  SettingField& bounds(Check c, double lo, double hi, const char* u) {
    check = c;
    min = lo;
    max = hi;
    unit = u;
    return *this;
  }
};

/// Every setting, in the order the JSON writes them.
const std::vector<SettingField>& settingsSchema();

/// The row at `path` ("light.ambientIntensity"); throws std::logic_error for a path no row has (a bug).
const SettingField& settingField(const std::string& path);

/// `v` within the row's hard range (Between: [min, max]; Open: just inside (min, max)); other checks
/// leave it.
double clampToRow(const SettingField& field, double v);

/// The field's value in `s` as a person types it: "0.1", "1,0,0", "fragment", "true".
std::string fieldText(const SettingField& field, const Settings& s);

/// Copies the field's value from `from` to `to`.
void copyField(const SettingField& field, const Settings& from, Settings& to);

/// A float's shortest round-trip decimal form ("0.1", not "0.10000000149011612").
std::string shortestText(float v);

}  // namespace lightlab

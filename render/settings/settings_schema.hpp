#pragma once
// The settings schema: one row per setting (JSON path, type, check, CLI flag, help, accessor) that drives
// the JSON reader and writer, validation and lightlab-render's options. Adding a setting is one row here
// plus its use. No CLI library here: the program turns the rows into its options.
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

/// The field's value in `s` as a person types it: "0.1", "1,0,0", "fragment", "true".
std::string fieldText(const SettingField& field, const Settings& s);

/// Copies the field's value from `from` to `to`.
void copyField(const SettingField& field, const Settings& from, Settings& to);

/// A float's shortest round-trip decimal form ("0.1", not "0.10000000149011612").
std::string shortestText(float v);

}  // namespace lightlab

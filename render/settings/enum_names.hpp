#pragma once
// Enum names by one idiom: a table per enum, each row a value with its name (JSON, the command line,
// reports) and its label (what the editor shows). toString, fromString, the settings schema and the
// UI's combos all read the same table; each enum declares `enumNames(E)` beside itself and defines its
// table in one place (the settings' in settings_schema.cpp).
#include <cstddef>
#include <string>
#include <vector>

namespace lightlab {

/// One row of an enum's table.
template <typename E>
struct EnumName {
  E value;
  const char* name;   ///< "inverse-transpose": in JSON, on the command line, in reports
  const char* label;  ///< "inverse transpose": in the editor
};

/// An enum's table: every value once, in the enum's order.
template <typename E>
struct EnumTable {
  const EnumName<E>* rows = nullptr;
  std::size_t count = 0;
  const EnumName<E>* begin() const { return rows; }
  const EnumName<E>* end() const { return rows + count; }
  std::size_t size() const { return count; }
};

/// The table over a constant array of rows.
template <typename E, std::size_t N>
constexpr EnumTable<E> enumTable(const EnumName<E> (&rows)[N]) {
  return {rows, N};
}

/// Every value of E, in the table's order.
template <typename E>
std::vector<E> enumValues() {
  std::vector<E> values;
  for (const EnumName<E>& row : enumNames(E{})) values.push_back(row.value);
  return values;
}

/// The row of `v` in its enum's table (found through `enumNames(E)`), or nullptr.
template <typename E>
const EnumName<E>* enumRow(E v) {
  for (const EnumName<E>& row : enumNames(E{}))
    if (row.value == v) return &row;
  return nullptr;
}

/// The name of `v`; "?" for a value outside the table.
template <typename E>
const char* enumName(E v) {
  const EnumName<E>* row = enumRow(v);
  return row ? row->name : "?";
}

/// The label of `v`; "?" for a value outside the table.
template <typename E>
const char* enumLabel(E v) {
  const EnumName<E>* row = enumRow(v);
  return row ? row->label : "?";
}

/// Sets `out` to the value named `name` (case-sensitive); false, leaving `out`, for an unknown name.
template <typename E>
bool enumFromName(const std::string& name, E& out) {
  for (const EnumName<E>& row : enumNames(E{})) {
    if (name == row.name) {
      out = row.value;
      return true;
    }
  }
  return false;
}

}  // namespace lightlab

// The enum tables, the one source of the enums' names and labels: every value once, in the enum's
// order, names and labels unique, each name read back to its value, and the settings schema, toString
// and the editor's combos reading the same rows.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "accuracy.hpp"
#include "reference_surfaces.hpp"
#include "settings.hpp"
#include "settings_schema.hpp"
#include "split_view.hpp"

namespace lightlab {
namespace {

template <typename E>
void expectAWholeTable(int count) {
  const EnumTable<E> table = enumNames(E{});
  ASSERT_EQ(int(table.size()), count);
  std::set<std::string> names, labels;
  int i = 0;
  for (const EnumName<E>& row : table) {
    EXPECT_EQ(int(row.value), i++) << row.name;  // every value, in the enum's order
    EXPECT_TRUE(names.insert(row.name).second) << row.name;
    EXPECT_TRUE(labels.insert(row.label).second) << row.label;
    EXPECT_STREQ(enumName(row.value), row.name);
    EXPECT_STREQ(enumLabel(row.value), row.label);
    E back{};
    if (int(row.value) == 0) back = E(1);
    ASSERT_TRUE(enumFromName(row.name, back)) << row.name;
    EXPECT_EQ(back, row.value);
  }
  E unchanged = E(count - 1);
  EXPECT_FALSE(enumFromName("no such name", unchanged));
  EXPECT_EQ(unchanged, E(count - 1));
  EXPECT_STREQ(enumName(E(count)), "?");
}

TEST(EnumNames, EveryTableHoldsEachValueOnceByUniqueNames) {
  expectAWholeTable<NormalMode>(3);
  expectAWholeTable<Weighting>(4);
  expectAWholeTable<Shading>(2);
  expectAWholeTable<NormalMatrixMode>(2);
  expectAWholeTable<ViewMode>(6);
  expectAWholeTable<AccuracyOption>(5);
  expectAWholeTable<AccuracyOptionReport::Measure>(3);
  expectAWholeTable<SurfaceKind>(6);
  expectAWholeTable<SplitMode>(kSplitModes);
  expectAWholeTable<SplitDifference>(kSplitDifferences);
}

// toString and fromString are the table's names; the schema's rows accept exactly them.
TEST(EnumNames, ToStringTheSchemaAndTheTablesAgree) {
  for (const EnumName<ViewMode>& row : enumNames(ViewMode{})) {
    EXPECT_STREQ(toString(row.value), row.name);
    ViewMode v{};
    ASSERT_TRUE(fromString(row.name, v));
    EXPECT_EQ(v, row.value);
  }
  EXPECT_STREQ(toString(NormalMatrixMode::InverseTranspose), "inverse-transpose");
  EXPECT_STREQ(toString(AccuracyOption::NormalMatrix), "normal-matrix");
  EXPECT_STREQ(measureLabel(AccuracyOptionReport::Measure::DifferenceFromFile),
               "difference from the file's normals");
  EXPECT_STREQ(toString(SurfaceKind::HeightField), "heightfield");
  auto namesOf = [](const char* path) {
    for (const SettingField& f : settingsSchema())
      if (f.path == path) return std::get<EnumRef>(f.value).names;
    return std::vector<std::string>{};
  };
  auto tableNames = [](auto e) {
    std::vector<std::string> names;
    for (const auto& row : enumNames(e)) names.emplace_back(row.name);
    return names;
  };
  EXPECT_EQ(namesOf("normals.mode"), tableNames(NormalMode{}));
  EXPECT_EQ(namesOf("normals.weighting"), tableNames(Weighting{}));
  EXPECT_EQ(namesOf("shading"), tableNames(Shading{}));
  EXPECT_EQ(namesOf("normalMatrix"), tableNames(NormalMatrixMode{}));
  EXPECT_EQ(namesOf("view"), tableNames(ViewMode{}));
  EXPECT_EQ(surfaceKinds().size(), enumNames(SurfaceKind{}).size());
  EXPECT_STREQ(splitModeLabel(SplitMode::Wipe), "A/B wipe");
  EXPECT_STREQ(enumName(SplitDifference::VertexFragment), "vertex-fragment");
}

}  // namespace
}  // namespace lightlab

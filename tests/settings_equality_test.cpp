// Settings' equality (defaulted, memberwise) notices a change in any one field: each schema row's field
// is changed alone, through the row's accessor, and both the whole Settings and the group holding the
// field (light, normals, arrows, camera, output, load) must compare unequal, by == and by !=.
#include <gtest/gtest.h>

#include <string>

#include "settings.hpp"
#include "settings_schema.hpp"

namespace lightlab {
namespace {

// `s` with the row's field changed to some other value.
Settings changedAt(const SettingField& f, Settings s) {
  struct Change {
    Settings& s;
    void operator()(const FieldRef<bool>& r) const { r(s) = !r(s); }
    void operator()(const FieldRef<int>& r) const { r(s) += 1; }
    void operator()(const FieldRef<float>& r) const { r(s) += 0.5f; }
    void operator()(const FieldRef<glm::vec3>& r) const { r(s).y += 0.5f; }
    void operator()(const FieldRef<glm::vec4>& r) const { r(s).w -= 0.5f; }
    void operator()(const EnumRef& e) const {
      const std::string now = e.name(s);
      e.set(s, e.names[0] == now ? e.names[1] : e.names[0]);
    }
  };
  std::visit(Change{s}, f.value);
  return s;
}

// Whether the group the row's path names compares unequal in `a` and `b`; true for a top-level field.
bool groupDiffers(const std::string& path, const Settings& a, const Settings& b) {
  const std::string group = path.substr(0, path.find('.'));
  if (group == "light") return a.light != b.light && !(a.light == b.light);
  if (group == "normals") return a.normals != b.normals && !(a.normals == b.normals);
  if (group == "arrows") return a.arrows != b.arrows && !(a.arrows == b.arrows);
  if (group == "camera") return a.camera != b.camera && !(a.camera == b.camera);
  if (group == "output") return a.output != b.output && !(a.output == b.output);
  if (group == "load") return a.load != b.load && !(a.load == b.load);
  return group == path;
}

TEST(SettingsEquality, NoticesAChangeInEachField) {
  const Settings base;
  int rows = 0;
  for (const SettingField& f : settingsSchema()) {
    SCOPED_TRACE(f.path);
    const Settings changed = changedAt(f, base);
    ASSERT_NE(fieldText(f, changed), fieldText(f, base)) << "the change changed nothing";
    EXPECT_FALSE(changed == base);
    EXPECT_TRUE(changed != base);
    EXPECT_TRUE(groupDiffers(f.path, changed, base));
    Settings back = changed;
    copyField(f, base, back);
    EXPECT_TRUE(back == base);  // and only that field differed
    ++rows;
  }
  EXPECT_EQ(rows, int(settingsSchema().size()));
}

TEST(SettingsEquality, EqualSettingsCompareEqual) {
  Settings a, b;
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a != b);
  a.light.direction = b.light.direction = {0.0f, -1.0f, 0.0f};
  a.normals.creaseDeg = b.normals.creaseDeg = 30.0f;
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a.normals == b.normals);
}

}  // namespace
}  // namespace lightlab

#include <gtest/gtest.h>

#include "scene.hpp"

namespace lightlab {
namespace {

TEST(Bounds, EmptyUntilExtended) {
  Bounds b;
  EXPECT_TRUE(b.empty());
  b.extend({1, 2, 3});
  b.extend({-1, 0, 3});
  EXPECT_FALSE(b.empty());
  EXPECT_EQ(b.center(), glm::vec3(0, 1, 3));
  EXPECT_FLOAT_EQ(b.radius(), 0.5f * std::sqrt(8.0f));
}

}  // namespace
}  // namespace lightlab

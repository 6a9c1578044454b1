#include "scene_source.hpp"

#include <gtest/gtest.h>

#include "error.hpp"

namespace lightlab {
namespace {

TEST(ModelStem, NamesTheModelSafelyForAFile) {
  EXPECT_EQ(modelStem("builtin:pyramid"), "pyramid");
  EXPECT_EQ(modelStem("builtin:sphere:1000"), "sphere");
  EXPECT_EQ(modelStem("/models/Damaged Helmet.glb"), "Damaged_Helmet");
  EXPECT_EQ(modelStem("a/b/Duck.gltf"), "Duck");
  EXPECT_EQ(modelStem(""), "scene");
}

TEST(ParseSize, AcceptsWxHWithinLimits) {
  int w = 0, h = 0;
  EXPECT_TRUE(parseSize("1280x720", 16384, w, h));
  EXPECT_EQ(w, 1280);
  EXPECT_EQ(h, 720);
  EXPECT_TRUE(parseSize("16384x1", 16384, w, h));  // the limit itself is allowed
  EXPECT_TRUE(parseSize("3X2", 16384, w, h));
  EXPECT_EQ(w, 3);
  EXPECT_EQ(h, 2);
  EXPECT_FALSE(parseSize("16385x1", 16384, w, h));
  EXPECT_FALSE(parseSize("0x720", 16384, w, h));
  EXPECT_FALSE(parseSize("1280x", 16384, w, h));
  EXPECT_FALSE(parseSize("12", 16384, w, h));
  EXPECT_FALSE(parseSize("99999x10", 16384, w, h));
  EXPECT_FALSE(parseSize("-5x10", 16384, w, h));
  EXPECT_FALSE(parseSize("12 x 10", 16384, w, h));
  EXPECT_EQ(w, 3);  // failures leave the outputs alone
  EXPECT_EQ(h, 2);
}

TEST(LoadScene, DispatchesBuiltinsAndFiles) {
  const Scene sphere = loadScene("builtin:sphere:200");
  EXPECT_EQ(sphere.source, "builtin:sphere:200");
  ASSERT_FALSE(sphere.meshes.empty());
  // A built-in's errors name the whole source; a path that is not builtin: goes to the glTF loader.
  try {
    loadScene("builtin:teapot");
    FAIL() << "no error for builtin:teapot";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("builtin:teapot: ", 0), 0u) << e.what();
  }
  try {
    loadScene("builtin_sphere.glb");
    FAIL() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("builtin_sphere.glb: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace lightlab

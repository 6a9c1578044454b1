// The move-only GL owners: the no-create state owns nothing, release() gives the name up without
// freeing it, and moves free exactly the object that was replaced. Shaders are used because a name
// is a live object (glIsShader) from its creation, with no bind needed.
#include <gtest/gtest.h>

#include <type_traits>

#include "gl_names.hpp"
#include "gl_objects.hpp"
#include "gl_test_util.hpp"

namespace lightlab {
namespace {

static_assert(!std::is_copy_constructible_v<gl::Buffer> && !std::is_copy_assignable_v<gl::Buffer>);
static_assert(std::is_nothrow_move_constructible_v<gl::Buffer> &&
              std::is_nothrow_move_assignable_v<gl::Buffer>);
static_assert(std::is_nothrow_constructible_v<gl::Program, gl::NoCreateT>);
// The tag must be named: `{}` is not a NoCreateT, so `Object x{{}}` cannot silently own nothing.
static_assert(!std::is_convertible_v<gl::NoCreateT::Init, gl::NoCreateT>);

TEST(GlObjects, NoCreateOwnsNothingAndMakesNoObject) {
  test::ensureContext();
  const auto before = test::liveShadersAndPrograms();
  {
    gl::VertexShader shader(gl::NoCreate);
    gl::Program program(gl::NoCreate);
    gl::Buffer buffer(gl::NoCreate);
    EXPECT_EQ(shader.id(), 0u);
    EXPECT_EQ(program.id(), 0u);
    EXPECT_EQ(buffer.id(), 0u);
    EXPECT_EQ(test::liveShadersAndPrograms(), before);
  }
  EXPECT_EQ(test::liveShadersAndPrograms(), before);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));  // destroying an empty owner deletes nothing
}

TEST(GlObjects, MovingARealObjectIntoANoCreateOneTransfersIt) {
  test::ensureContext();
  gl::FragmentShader target(gl::NoCreate);
  gl::FragmentShader source;
  const GLuint id = source.id();
  ASSERT_NE(id, 0u);
  target = std::move(source);
  EXPECT_EQ(target.id(), id);
  EXPECT_EQ(source.id(), 0u);  // the moved-from state is part of the contract
  EXPECT_TRUE(glIsShader(id));
  target.reset();
  EXPECT_FALSE(glIsShader(id));
}

TEST(GlObjects, ReleaseGivesTheNameUpWithoutFreeingIt) {
  test::ensureContext();
  GLuint id = 0, released = 0;
  {
    gl::VertexShader shader;
    id = shader.id();
    ASSERT_NE(id, 0u);
    released = shader.release();
    EXPECT_EQ(shader.id(), 0u);
    EXPECT_EQ(shader.release(), 0u);  // nothing left to give up
  }
  EXPECT_EQ(released, id);
  EXPECT_TRUE(glIsShader(id)) << "release() freed the object, or the destructor did after it";
  gl::VertexShader adopted(released);  // and back into an owner, which frees it
  EXPECT_EQ(adopted.id(), id);
  adopted.reset();
  EXPECT_FALSE(glIsShader(id));
}

TEST(GlObjects, MoveAssignmentFreesTheReplacedObjectOnly) {
  test::ensureContext();
  gl::Program a, b;
  const GLuint oldA = a.id(), oldB = b.id();
  a = std::move(b);
  EXPECT_FALSE(glIsProgram(oldA));
  EXPECT_TRUE(glIsProgram(oldB));
  EXPECT_EQ(a.id(), oldB);
  a = std::move(a);  // a self-move must not free what it owns
  EXPECT_TRUE(glIsProgram(oldB));
  EXPECT_EQ(a.id(), oldB);
}

}  // namespace
}  // namespace lightlab

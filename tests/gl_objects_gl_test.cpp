// The move-only GL owners: the no-create state owns nothing, release() gives the name up without
// freeing it, and moves free exactly the object that was replaced. Shaders are used because a name
// is a live object (glIsShader) from its creation, with no bind needed. Then the census of live objects
// (gl_census.hpp) that every GL test process takes at teardown: it sees each kind while its owner
// lives, nothing once the owner is gone, and fails the process for an object left alive.
#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <type_traits>

#include "gl_census.hpp"
#include "gl_names.hpp"
#include "gl_objects.hpp"
#include "gl_test_util.hpp"

namespace lightlab {
namespace gl {
// What GoogleTest prints for a census in a failed comparison.
void PrintTo(const LiveObjects& live, std::ostream* os) { *os << live.describe(); }
}  // namespace gl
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

// Each kind made through its owner and bound (GL makes the object at its first bind), then checked
// name by name against a census taken before: exactly the owner's name is added, and all are gone with
// the owners.
TEST(GlCensus, SeesEachKindWhileItsOwnerLivesAndNoneAfter) {
  test::ensureContext();
  const gl::LiveObjects before = gl::liveObjects();
  {
    gl::Buffer buffer;
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    gl::VertexArray vao;
    glBindVertexArray(vao.id());
    glBindVertexArray(0);
    gl::Texture texture;
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glBindTexture(GL_TEXTURE_2D, 0);
    gl::Framebuffer framebuffer;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::Renderbuffer renderbuffer;
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer.id());
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    gl::Query query;
    glBeginQuery(GL_SAMPLES_PASSED, query.id());
    glEndQuery(GL_SAMPLES_PASSED);
    gl::Program program;
    gl::FragmentShader shader;
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    const gl::LiveObjects during = gl::liveObjects();
    const std::pair<gl::Kind, GLuint> owned[] = {{gl::Kind::Buffer, buffer.id()},
                                                 {gl::Kind::VertexArray, vao.id()},
                                                 {gl::Kind::Texture, texture.id()},
                                                 {gl::Kind::Framebuffer, framebuffer.id()},
                                                 {gl::Kind::Renderbuffer, renderbuffer.id()},
                                                 {gl::Kind::Query, query.id()},
                                                 {gl::Kind::Program, program.id()},
                                                 {gl::Kind::Shader, shader.id()}};
    for (const auto& [kind, id] : owned) {
      SCOPED_TRACE(gl::kindName(kind));
      std::vector<GLuint> expected = before.of(kind);
      expected.push_back(id);
      std::sort(expected.begin(), expected.end());
      EXPECT_EQ(during.of(kind), expected);
    }
    EXPECT_EQ(during.total(), before.total() + 8);
  }
  const gl::LiveObjects after = gl::liveObjects();
  EXPECT_EQ(after, before) << "alive after their owners: " << after.describe();
}

TEST(GlCensus, DescribesWhatIsAlive) {
  gl::LiveObjects live;
  EXPECT_EQ(live.describe(), "none");
  live.names[std::size_t(gl::Kind::Texture)] = {3, 7};
  live.names[std::size_t(gl::Kind::Buffer)] = {4};
  EXPECT_EQ(live.total(), 3u);
  EXPECT_EQ(live.describe(), "1 buffer (4), 2 textures (3, 7)");
}

// A texture given up by its owner and never freed: the context's teardown census names it and the
// process exits 1, after a test body that passed.
TEST(GlCensusDeathTest, ATextureLeftAliveFailsTheProcessAtTeardown) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        test::ensureContext();
        gl::Texture texture;
        glBindTexture(GL_TEXTURE_2D, texture.id());
        glBindTexture(GL_TEXTURE_2D, 0);
        [[maybe_unused]] const GLuint leaked = texture.release();
        std::exit(0);  // static destructors run: the context's census among them
      },
      ::testing::ExitedWithCode(1),
      "GL objects alive at context teardown, their owners gone: 1 texture \\([0-9]+\\)");
}

}  // namespace
}  // namespace lightlab

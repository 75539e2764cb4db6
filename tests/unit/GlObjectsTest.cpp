// gl::Object's ownership rules, checked without an OpenGL context: the type traits at compile
// time, and creation/deletion through traits that count instead of calling OpenGL.
#include "llum/gl/GlObjects.h"
#include "llum/gl/Program.h"

#include <gtest/gtest.h>

#include <type_traits>
#include <vector>

using namespace llum;

static_assert(!std::is_copy_constructible_v<gl::Buffer>);
static_assert(!std::is_copy_assignable_v<gl::Buffer>);
static_assert(std::is_nothrow_move_constructible_v<gl::Buffer>);
static_assert(std::is_nothrow_move_assignable_v<gl::VertexArray>);
static_assert(!std::is_copy_constructible_v<gl::Program>);
static_assert(std::is_nothrow_move_constructible_v<gl::Program>);

namespace {

std::vector<GLuint> destroyed;
GLuint nextId = 1;

struct CountingTraits {
    static GLuint create() { return nextId++; }
    static void destroy(GLuint id) { destroyed.push_back(id); }
};
using Counted = gl::Object<CountingTraits>;

} // namespace

TEST(GlObjects, AnEmptyObjectDeletesNothing) {
    destroyed.clear();
    {
        Counted empty;
        EXPECT_EQ(empty.id(), 0u);
        EXPECT_FALSE(empty);
        gl::Buffer buffer; // no context here: an empty wrapper must make no GL call
        EXPECT_EQ(buffer.id(), 0u);
    }
    EXPECT_TRUE(destroyed.empty());
}

TEST(GlObjects, MoveHandsOverTheNameAndEachNameIsDeletedOnce) {
    destroyed.clear();
    nextId = 10;
    {
        Counted a = Counted::create();
        Counted b = Counted::create();
        ASSERT_EQ(a.id(), 10u);
        ASSERT_EQ(b.id(), 11u);
        Counted c = std::move(a); // construction: a is left empty
        EXPECT_EQ(a.id(), 0u);
        EXPECT_EQ(c.id(), 10u);
        c = std::move(b); // assignment: c's old name (10) is deleted first
        EXPECT_EQ(destroyed, std::vector<GLuint>{10u});
        EXPECT_EQ(c.id(), 11u);
        EXPECT_EQ(b.id(), 0u);
        const GLuint released = c.release(); // the caller's now: not deleted
        EXPECT_EQ(released, 11u);
        EXPECT_FALSE(c);
    }
    EXPECT_EQ(destroyed, std::vector<GLuint>{10u});
}

#include "gl/GlTestUtil.h"

#include "llum/gl/GlObjects.h"
#include "llum/gl/Program.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

using namespace llum;

TEST(GlObjects, MoveTransfersOwnershipAndDestructorDeletes) {
    test::renderer(); // a current context
    GLuint id = 0;
    {
        gl::Buffer a = gl::Buffer::create();
        id = a.id();
        glBindBuffer(GL_ARRAY_BUFFER, id); // a name becomes a buffer object once bound
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        ASSERT_NE(id, 0u);
        gl::Buffer b = std::move(a);
        EXPECT_EQ(a.id(), 0u);
        EXPECT_EQ(b.id(), id);
        EXPECT_TRUE(glIsBuffer(id));
        gl::Buffer c;
        c = std::move(b);
        EXPECT_EQ(b.id(), 0u);
        EXPECT_EQ(c.id(), id);
    }
    EXPECT_FALSE(glIsBuffer(id));
}

TEST(GlObjects, ReleaseGivesUpOwnership) {
    test::renderer();
    gl::VertexArray v = gl::VertexArray::create();
    const GLuint id = v.release();
    EXPECT_EQ(v.id(), 0u);
    glBindVertexArray(id);
    glBindVertexArray(0);
    EXPECT_TRUE(glIsVertexArray(id));
    glDeleteVertexArrays(1, &id);
}

TEST(GlProgram, CompileErrorNamesTheStageTheFileTheLogAndNumberedSource) {
    test::renderer();
    gl::StageSource vs{
        GL_VERTEX_SHADER,
        {{"prelude", "#version 330 core"},
         {"student.vert", "in vec3 vertex;\nvoid main() {\n  gl_Position = vertex;\n}"}}};
    gl::StageSource fs{
        GL_FRAGMENT_SHADER,
        {{"prelude", "#version 330 core"},
         {"student.frag", "out vec4 FragColor;\nvoid main() { FragColor = vec4(1); }"}}};
    try {
        gl::Program p({vs, fs}, {{"vertex", 0}});
        FAIL() << "a vec3 assigned to gl_Position must not compile";
    } catch (const GlError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("vertex shader (student.vert) does not compile"), std::string::npos)
            << msg;
        EXPECT_NE(msg.find("student.vert:3"), std::string::npos) << msg; // the log, mapped
        EXPECT_NE(msg.find("   3    gl_Position = vertex;"), std::string::npos) << msg;
    }
}

TEST(GlProgram, ALinkErrorPointsAtTheDeclarationsItNames) {
    test::renderer();
    // The stages disagree on a varying's type: the driver's link log names the variable but
    // no line; llum adds where each stage declares it.
    gl::StageSource vs{GL_VERTEX_SHADER,
                       {{"prelude", "#version 330 core\n"},
                        {"student.vert", "in vec3 vertex;\nout vec3 fcolor;\nvoid main() {\n"
                                         "    fcolor = vertex;\n"
                                         "    gl_Position = vec4(vertex, 1.0);\n}\n"}}};
    gl::StageSource fs{GL_FRAGMENT_SHADER,
                       {{"prelude", "#version 330 core\n"},
                        {"student.frag", "out vec4 FragColor;\n\nin vec4 fcolor;\n"
                                         "void main() { FragColor = fcolor; }\n"}}};
    try {
        gl::Program p({vs, fs}, {{"vertex", 0}});
        FAIL() << "a vec3 output read as a vec4 input must not link";
    } catch (const GlError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("the program student.vert + student.frag does not link"),
                  std::string::npos)
            << msg;
        EXPECT_NE(msg.find("fcolor"), std::string::npos) << msg; // the driver's log
        EXPECT_NE(msg.find("student.vert:2: out vec3 fcolor;"), std::string::npos) << msg;
        EXPECT_NE(msg.find("student.frag:3: in vec4 fcolor;"), std::string::npos) << msg;
        EXPECT_EQ(msg.find("student.vert:1"), std::string::npos) << msg; // vertex is fine
    }
}

TEST(GlProgram, ActiveUniformsAreCachedAtLink) {
    test::renderer();
    gl::StageSource vs{
        GL_VERTEX_SHADER,
        {{"prelude", "#version 330 core"},
         {"a.vert", "in vec3 vertex;\nuniform mat4 proj;\nuniform vec4 posFocus[4];\n"
                    "void main() { gl_Position = proj * vec4(vertex, 1) + posFocus[2]; }"}}};
    gl::StageSource fs{GL_FRAGMENT_SHADER,
                       {{"prelude", "#version 330 core"},
                        {"a.frag", "out vec4 FragColor;\nvoid main() { FragColor = vec4(1); }"}}};
    gl::Program p({vs, fs}, {{"vertex", 0}});
    EXPECT_GE(p.uniform("proj"), 0);
    EXPECT_GE(p.uniform("posFocus[0]"), 0);
    EXPECT_EQ(p.uniform("view"), -1);
    EXPECT_EQ(p.attribute("vertex"), 0);
}

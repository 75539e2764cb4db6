#include "gl/GlTestUtil.h"

#include "llum/gl/RenderTarget.h"

#include "llum/core/Error.h"

#include <gtest/gtest.h>

using namespace llum;

// An error an earlier call left on the context (here an invalid enum) is not the target's:
// making one still works, and the error is gone once it has been made (RenderTarget reads
// the errors before its own calls, so that what it checks afterwards is its own).
TEST(RenderTarget, AnEarlierCallsErrorIsNotTheTargets) {
    test::renderer();
    while (glGetError() != GL_NO_ERROR) {
    }
    glEnable(GLenum(0x7fff)); // no such capability: GL_INVALID_ENUM
    gl::RenderTarget target(8, 4, 1);
    EXPECT_EQ(target.width(), 8);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    target.bind();
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const Image image = target.readback();
    ASSERT_EQ(image.width, 8);
    EXPECT_EQ(image.pixels[0], 255);
    EXPECT_EQ(image.pixels[1], 0);
}

// The target's own failure still throws: more samples than the driver has.
TEST(RenderTarget, ItsOwnFailureStillThrows) {
    test::renderer();
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    EXPECT_THROW(gl::RenderTarget(8, 4, maxSamples + 1), GlError);
}

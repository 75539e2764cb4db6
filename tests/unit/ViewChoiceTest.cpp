// `--view` and `--up`: the angles parsed, the camera put where the angles say (worked by
// hand), a model's up axis from its format and its shape, and a generated Z-up model drawn
// standing (its apex at the top of the CPU renderer's image).
#include "llum/scene/ViewChoice.h"
#include "llum/scene/SceneLoader.h"
#include "llum/soft/SoftRenderer.h"

#include "TestData.h"
#include "llum/core/Error.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace llum;
namespace fs = std::filesystem;

namespace {

void expectNear(const glm::vec3& a, const glm::vec3& b, float eps = 1e-5f) {
    EXPECT_NEAR(a.x, b.x, eps) << "x";
    EXPECT_NEAR(a.y, b.y, eps) << "y";
    EXPECT_NEAR(a.z, b.z, eps) << "z";
}

// A square pyramid 1 wide with its apex 3 up the file's +Z: made in a Z-up tool, saved as OBJ.
fs::path zUpPyramid(const std::string& name) {
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "view-choice";
    fs::create_directories(dir);
    const fs::path p = dir / name;
    std::ofstream(p) << "v -0.5 -0.5 0\nv 0.5 -0.5 0\nv 0.5 0.5 0\nv -0.5 0.5 0\nv 0 0 3\n"
                        "f 1 4 3 2\nf 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\n";
    return p;
}

// How many pixels of row `y` are not the background (black).
int coveredInRow(const Image& image, int y) {
    int n = 0;
    for (int x = 0; x < image.width; ++x) {
        const std::uint8_t* p = &image.pixels[(std::size_t(y) * image.width + x) * 4];
        n += p[0] != 0 || p[1] != 0 || p[2] != 0;
    }
    return n;
}

} // namespace

TEST(ViewChoice, TheAnglesAreParsedOrRefusedInOneLine) {
    const ViewAngles v = parseViewAngles("30,-20");
    EXPECT_EQ(v.azimuth, 30.0f);
    EXPECT_EQ(v.elevation, -20.0f);
    EXPECT_FALSE(v.distance);
    EXPECT_EQ(parseViewAngles("0,0,4.5").distance.value_or(0.0f), 4.5f);
    for (const char* bad : {"30", "a,b", "0,90", "0,-90", "0,0,0", "1,2,3,4", "1,2,", "", "1;2"})
        EXPECT_THROW(parseViewAngles(bad), UsageError) << bad;
    EXPECT_EQ(parseUpAxis("z"), UpAxis::Z);
    EXPECT_EQ(parseUpAxis("auto"), UpAxis::Auto);
    EXPECT_THROW(parseUpAxis("Y+"), UsageError);
}

TEST(ViewChoice, TheCameraGoesWhereTheAnglesSay) {
    Camera c;
    c.target = {1.0f, 2.0f, 3.0f};
    c.eye = c.target + glm::vec3(0.0f, 0.0f, 5.0f);
    c.near = 1.0f;
    c.far = 20.0f;
    const glm::vec3 y(0, 1, 0), z(0, 0, 1);
    // Azimuth 90 with Y up and front +Z: from up x front = +X, at the same distance.
    placeCamera(c, y, z, {90.0f, 0.0f, std::nullopt});
    expectNear(c.eye, c.target + glm::vec3(5.0f, 0.0f, 0.0f));
    expectNear(c.up, y);
    // Elevation 30: 5 sin 30 = 2.5 up, 5 cos 30 = 4.330127 out front.
    placeCamera(c, y, z, {0.0f, 30.0f, std::nullopt});
    expectNear(c.eye, c.target + glm::vec3(0.0f, 2.5f, 4.330127f));
    EXPECT_FLOAT_EQ(c.near, 1.0f);
    // Twice as far: near and far twice too.
    placeCamera(c, y, z, {0.0f, 0.0f, 10.0f});
    expectNear(c.eye, c.target + glm::vec3(0.0f, 0.0f, 10.0f));
    EXPECT_FLOAT_EQ(c.near, 2.0f);
    EXPECT_FLOAT_EQ(c.far, 40.0f);
    // Z up, front -Y (Blender's front view), azimuth 90: from Z x -Y = +X.
    placeCamera(c, z, glm::vec3(0, -1, 0), {90.0f, 0.0f, 1.0f});
    expectNear(c.eye, c.target + glm::vec3(1.0f, 0.0f, 0.0f));
    expectNear(c.up, z);
}

TEST(ViewChoice, AutoTakesTheFormatsUpUnlessTheModelLiesOnItsSide) {
    EXPECT_EQ(formatUpAxis("a.3ds"), UpAxis::Z);
    EXPECT_EQ(formatUpAxis("a.STL"), UpAxis::Z);
    EXPECT_EQ(formatUpAxis("a.blend"), UpAxis::Z);
    for (const char* f : {"a.obj", "a.ply", "a.off", "a.gltf", "a.glb"})
        EXPECT_EQ(formatUpAxis(f), UpAxis::Y) << f;
    // The bunny's box (0.155, 0.152, 0.12): Y is not its shortest side, so Y.
    EXPECT_EQ(autoUpAxis("bunny.obj", {0.155f, 0.152f, 0.12f}), UpAxis::Y);
    // A cube: the format's.
    EXPECT_EQ(autoUpAxis("cube.3ds", {2.0f, 2.0f, 2.0f}), UpAxis::Z);
    EXPECT_EQ(autoUpAxis("cube.obj", {2.0f, 2.0f, 2.0f}), UpAxis::Y);
    // glmark2's horse.3ds, its box along the file's own axes (1.25, 1.70, 0.77): shortest
    // along Z, 2.2x longer along Y: made Y-up.
    EXPECT_EQ(autoUpAxis("horse.3ds", {1.25f, 1.70f, 0.77f}), UpAxis::Y);
    // Within 5%: the format's stays (2.53 * 1.05 = 2.6565 > 2.6).
    EXPECT_EQ(autoUpAxis("a.3ds", {4.49f, 2.6f, 2.53f}), UpAxis::Z);
    // A tall thing saved Z-up as OBJ: Z.
    EXPECT_EQ(autoUpAxis("pyramid.obj", {1.0f, 1.0f, 3.0f}), UpAxis::Z);
    // A 3DS file's Z is the mesh's +Y once imported (Assimp turns it), its +Y the mesh's -Z.
    expectNear(meshDirection("h.3ds", {0, 0, 1}), {0, 1, 0});
    expectNear(meshDirection("h.3ds", {0, 1, 0}), {0, 0, -1});
    expectNear(fileDirection("h.3ds", meshDirection("h.3ds", {0.2f, 0.3f, 0.4f})),
               {0.2f, 0.3f, 0.4f});
    expectNear(meshDirection("h.obj", {0, 1, 0}), {0, 1, 0});
}

TEST(ViewChoice, AZUpModelAloneIsDrawnStandingAndUpOverridesIt) {
    const fs::path model = zUpPyramid("pyramid.obj");
    Scene scene = sceneForModel(model);
    expectNear(scene.camera.up, {0, 0, 1});
    // From the front of a Z-up model: -Y.
    expectNear(glm::normalize(scene.camera.eye - scene.camera.target), {0, -1, 0});
    scene.image.width = scene.image.height = 64;
    const Image standing = SoftRenderer().render(scene);
    // The apex up: the silhouette narrows toward the top. Rows a fifth from the top and from
    // the bottom of the covered band.
    int top = -1, bottom = -1;
    for (int y = 0; y < 64; ++y)
        if (coveredInRow(standing, y) > 0) {
            top = top < 0 ? y : top;
            bottom = y;
        }
    ASSERT_GT(bottom - top, 20) << "a tall pyramid is tall in the image";
    const int band = bottom - top;
    EXPECT_LT(coveredInRow(standing, top + band / 5), coveredInRow(standing, bottom - band / 5));

    // --up y: the file's Y is up, seen from +Z: down the pyramid's axis, a square, as wide at
    // the top as at the bottom and not tall.
    LoadOptions y;
    y.up = UpAxis::Y;
    Scene along = sceneForModel(model, y);
    expectNear(along.camera.up, {0, 1, 0});
    expectNear(glm::normalize(along.camera.eye - along.camera.target), {0, 0, 1});
    // --view 90,0: from the right of the front, +X, Z still up.
    LoadOptions side;
    side.view = ViewAngles{90.0f, 0.0f, std::nullopt};
    const Scene right = sceneForModel(model, side);
    expectNear(glm::normalize(right.camera.eye - right.camera.target), {1, 0, 0});
    // With a distance: 3 radii of the model's sphere, which TG made the unit sphere.
    side.view->distance = 3.0f;
    const Scene far = sceneForModel(model, side);
    EXPECT_NEAR(glm::length(far.camera.eye - far.camera.target), 3.0f, 1e-5f);
    EXPECT_GT(far.camera.near, 0.0f);
    EXPECT_GT(far.camera.far, 4.0f);
}

TEST(ViewChoice, GlmarksHorseStandsOnItsFeet) {
    const fs::path horse = "/usr/share/glmark2/models/horse.3ds";
    LLUM_REQUIRE_TEST_DATA(horse, "glmark2-data");
    const Scene scene = sceneForModel(horse);
    // Its file's +Y (its box: 1.25, 1.70, 0.77 along the file's X, Y, Z) is the mesh's -Z.
    expectNear(scene.camera.up, {0, 0, -1});
    // Seen from its file's front, +Z: the mesh's +Y.
    expectNear(glm::normalize(scene.camera.eye - scene.camera.target), {0, 1, 0});
}

TEST(ViewChoice, AScenesCameraTurnsAboutItsOwnUp) {
    Camera c;
    c.eye = {0.0f, 3.0f, 4.0f}; // 5 away, looking down a little
    c.target = {0.0f, 0.0f, 0.0f};
    LoadOptions o;
    applyView(c, o); // neither given: nothing moves
    expectNear(c.eye, {0.0f, 3.0f, 4.0f});
    o.view = ViewAngles{90.0f, 0.0f, std::nullopt};
    applyView(c, o);
    // Azimuth 0 is its own direction laid level (+Z); 90 from up x front = +X; 5 away.
    expectNear(c.eye, {5.0f, 0.0f, 0.0f});
    o.up = UpAxis::Z;
    o.view = ViewAngles{0.0f, 0.0f, std::nullopt};
    applyView(c, o);
    expectNear(c.eye, {0.0f, -5.0f, 0.0f});
    expectNear(c.up, {0, 0, 1});
}

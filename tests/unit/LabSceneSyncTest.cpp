// What a front end's GPU copy of the session's scene must take (lab::syncScene), a scene opened
// and saved with the status line saying so, and `--size WxH`.
#include "llum/lab/SceneSync.h"

#include "llum/core/Error.h"
#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include <unistd.h>

using namespace llum;

namespace {

struct Uploads {
    int all = 0;
    std::vector<std::size_t> objects;
};

void sync(lab::Session& s, Uploads& u) {
    lab::syncScene(
        s, [&] { ++u.all; }, [&](std::size_t i) { u.objects.push_back(i); });
}

} // namespace

TEST(LabSceneSync, ANewSceneIsUploadedWholeThenOnlyWhatChanged) {
    lab::Session s;
    s.setScene(defaultScene(), "");
    ASSERT_GE(s.scene.objects.size(), 2u);
    Uploads u;
    sync(s, u);
    EXPECT_EQ(u.all, 1);
    EXPECT_TRUE(u.objects.empty());
    sync(s, u); // nothing changed
    EXPECT_EQ(u.all, 1);
    EXPECT_TRUE(u.objects.empty());
    // Object 1 lit with face normals: rebuilt from its spec as buildObject builds it.
    s.scene.objects[1].spec.normals = NormalsMode::Face;
    s.markRebuild(1);
    Object byHand;
    byHand.spec = s.scene.objects[1].spec;
    byHand.transform = s.scene.objects[1].transform;
    buildObject(byHand);
    // Object 0 a new material: its mesh takes it, no rebuild.
    Material m = Material::defaults();
    m.diffuse = {0.1f, 0.2f, 0.3f};
    s.setMaterial(0, m);
    sync(s, u);
    EXPECT_EQ(u.all, 1);
    EXPECT_EQ(u.objects, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(s.scene.objects[1].mesh.vertexCount(), byHand.mesh.vertexCount());
    EXPECT_EQ(s.scene.objects[1].mesh.normals, byHand.mesh.normals);
    ASSERT_TRUE(s.scene.objects[0].mesh.uniformMaterial());
    EXPECT_EQ(s.scene.objects[0].mesh.uniformMaterial()->diffuse, m.diffuse);
    EXPECT_EQ(s.dirty, std::vector<std::uint8_t>(s.scene.objects.size(), 0));
}

TEST(LabSceneSync, AFailedRebuildChangesNoMeshAndKeepsEveryMark) {
    lab::Session s;
    s.setScene(defaultScene(), "");
    Uploads u;
    sync(s, u);
    const std::size_t drawn = s.scene.objects[0].mesh.vertexCount();
    s.scene.objects[0].spec.primitive.reset();
    s.scene.objects[0].spec.mesh = "/nonexistent/llum-model.obj";
    s.markRebuild(0);
    s.markRebuild(1);
    EXPECT_THROW(sync(s, u), Error);
    EXPECT_TRUE(u.objects.empty());
    EXPECT_EQ(u.all, 1);
    EXPECT_EQ(s.scene.objects[0].mesh.vertexCount(), drawn);
    EXPECT_EQ(s.dirty[0], lab::Session::REBUILD);
    EXPECT_EQ(s.dirty[1], lab::Session::REBUILD);
}

TEST(LabSceneSync, SavingAndOpeningSayItInTheSessionsLanguage) {
    const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                       ("llum-sync-" + std::to_string(::getpid()) + ".json");
    lab::Session s;
    s.setScene(defaultScene(), "");
    s.scene.shading = Shading::Flat;
    s.language = Language::Catalan;
    lab::saveScene(s, file);
    EXPECT_EQ(s.status, message("view.saved", Language::Catalan, {file.string()}));
    lab::Session t;
    t.language = Language::Spanish;
    lab::openScene(t, file);
    EXPECT_EQ(t.status, message("view.opened", Language::Spanish, {file.string()}));
    EXPECT_EQ(t.scene.shading, Shading::Flat);
    EXPECT_EQ(t.source, file);
    EXPECT_TRUE(t.reuploadAll);
    std::filesystem::remove(file);
    EXPECT_THROW(lab::openScene(t, file), Error);
    EXPECT_EQ(t.scene.shading, Shading::Flat); // left as it was
}

TEST(LabSceneSync, TheViewSizeIsWxHWithinItsRange) {
    EXPECT_EQ(lab::parseViewSize("640x400"), glm::ivec2(640, 400));
    EXPECT_EQ(lab::parseViewSize("1X16384"), glm::ivec2(1, 16384));
    for (const char* bad : {"640", "640x", "0x10", "10x16385", "640x400x", "640*400", "x400"}) {
        try {
            lab::parseViewSize(bad);
            ADD_FAILURE() << bad << " accepted";
        } catch (const UsageError& e) {
            EXPECT_EQ(std::string(e.what()),
                      std::string("--size: expected WxH with 1 <= W, H <= 16384, got \"") + bad +
                          "\"");
        }
    }
}

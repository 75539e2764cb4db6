// The lecture reproduced: `llum figures`, `llum experiment` and `llum bench --sweep`, driven
// through the binary (each needs a GL context: llvmpipe in CI).
#include "Tolerance.h"
#include "cli/CliRun.h"

#include "llum/core/Camera.h"
#include "llum/core/Composite.h"
#include "llum/core/Image.h"
#include "llum/core/ImageCompare.h"
#include "llum/core/Lighting.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace llum::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* BUNNY = "/usr/share/glmark2/models/bunny.obj";

llum::Image crop(const llum::Image& im, const json& panel) {
    llum::Image out(panel["width"].get<int>(), panel["height"].get<int>());
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            out.set(x, y, im.at(panel["x"].get<int>() + x, panel["y"].get<int>() + y));
    return out;
}

double luminance(glm::u8vec4 c) {
    return (c.r + c.g + c.b) / 3.0;
}

double luminance(glm::vec3 c) {
    c = glm::clamp(c, 0.0f, 1.0f);
    return 255.0 * (c.r + c.g + c.b) / 3.0;
}

std::size_t distinctColours(const llum::Image& im) {
    std::set<std::uint32_t> s;
    for (std::size_t i = 0; i < im.pixels.size(); i += 4)
        s.insert(im.pixels[i] | im.pixels[i + 1] << 8 | im.pixels[i + 2] << 16);
    return s.size();
}

bool covered(const llum::Image& im, int x, int y) {
    const glm::u8vec4 c = im.at(x, y);
    return c.r || c.g || c.b;
}

// SPEC §2 at an object-space point of the scene's first object, normal +Z (the quad).
glm::vec3 spec2(const llum::Scene& s, glm::vec3 p) {
    const glm::mat4 view = s.camera.view();
    const glm::mat4& tg = s.objects[0].transform;
    const glm::vec3 P = glm::vec3(view * tg * glm::vec4(p, 1.0f));
    const glm::vec3 N = glm::normalize(llum::normalMatrix(view, tg) * glm::vec3(0, 0, 1));
    const llum::Mesh& m = s.objects[0].mesh;
    const llum::Material mat{m.ambient[0], m.diffuse[0], m.specular[0], m.shininess[0]};
    const auto lights = llum::eyeLights(s, view);
    return llum::shade(P, N, mat, s.ambient, lights, s.specular);
}

// Where an object-space point of the first object lands (pixel, row 0 at the top), computed
// from the scene's camera as SPEC §2 draws it.
glm::vec2 windowOf(const llum::Scene& s, glm::vec3 p) {
    const glm::vec4 clip = s.camera.proj(float(s.image.width) / float(s.image.height)) *
                           s.camera.view() * s.objects[0].transform * glm::vec4(p, 1.0f);
    return {(clip.x / clip.w * 0.5f + 0.5f) * float(s.image.width),
            (0.5f - clip.y / clip.w * 0.5f) * float(s.image.height)};
}

// The first object's front-facing triangles of at least `minArea` pixels, as window corners.
std::vector<std::array<glm::vec2, 3>> frontTriangles(const llum::Scene& s, float minArea) {
    std::vector<std::array<glm::vec2, 3>> out;
    const llum::Mesh& m = s.objects[0].mesh;
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const std::array<glm::vec2, 3> w = {windowOf(s, m.positions[m.indices[t]]),
                                            windowOf(s, m.positions[m.indices[t + 1]]),
                                            windowOf(s, m.positions[m.indices[t + 2]])};
        const float area =
            -0.5f * ((w[1].x - w[0].x) * (w[2].y - w[0].y) - (w[2].x - w[0].x) * (w[1].y - w[0].y));
        if (area >= minArea)
            out.push_back(w);
    }
    return out;
}

// Numbers in a JSON text with `digits` or more significant digits (float noise).
std::size_t longNumbers(const std::string& text, int digits) {
    std::size_t found = 0;
    int run = 0;
    bool leading = true;
    for (char c : text + " ") {
        if (c >= '0' && c <= '9') {
            if (!(leading && c == '0')) {
                leading = false;
                ++run;
            }
        } else if (c != '.') {
            found += run >= digits;
            run = 0;
            leading = true;
        }
    }
    return found;
}

const json* figure(const json& manifest, const std::string& name) {
    for (const json& f : manifest["figures"])
        if (f["name"] == name)
            return &f;
    return nullptr;
}

} // namespace

// One process renders the gallery once and checks every figure (each ctest test is its own
// process: a test per figure would render the gallery once per figure).
TEST(FiguresGLTest, GalleryIsCompleteAndShowsTheLecture) {
    ASSERT_TRUE(fs::exists(BUNNY)) << "glmark2-data is installed in CI (scripts/setup.sh)";
    const fs::path dir = freshDir("figures");
    const RunResult r = runLlum({"figures", "--out", dir.string(), "--size", "128"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream mf(dir / "figures.json");
    ASSERT_TRUE(mf) << "figures.json";
    const json manifest = json::parse(mf);
    const std::string index = readText(dir / "index.html");

    const std::vector<std::string> expected = {
        "model-terms",      "vs-vs-fs",      "flat-gouraud",
        "provoking-vertex", "vs-limitation", "light-approach",
        "subdivisions",     "normals",       "final"};
    ASSERT_EQ(manifest["figures"].size(), expected.size());
    for (const std::string& name : expected) {
        SCOPED_TRACE(name);
        const json* f = figure(manifest, name);
        ASSERT_NE(f, nullptr);
        const fs::path png = dir / (*f)["file"].get<std::string>();
        ASSERT_TRUE(fs::exists(png));
        EXPECT_NE(r.out.find(png.filename().string()), std::string::npos);
        const llum::Image im = llum::readPng(png);
        EXPECT_EQ(im.width, (*f)["width"].get<int>());
        EXPECT_EQ(im.height, (*f)["height"].get<int>());
        EXPECT_NE(index.find("src=\"" + png.filename().string() + "\""), std::string::npos);
        EXPECT_FALSE((*f)["caption_en"].get<std::string>().empty());
        EXPECT_FALSE((*f)["caption_ca"].get<std::string>().empty());
        ASSERT_GE((*f)["panels"].size(), 2u);
        for (const json& p : (*f)["panels"]) {
            EXPECT_EQ(p["width"].get<int>(), name == "light-approach" ? 64 : 128);
            // A rendered panel, not a blank page: the object over the clear colour.
            EXPECT_GE(distinctColours(crop(im, p)), 2u) << p["label"];
        }
        ASSERT_FALSE((*f)["scenes"].empty());
        for (const json& s : (*f)["scenes"]) {
            ASSERT_TRUE(fs::exists(dir / s.get<std::string>())) << s;
            EXPECT_NO_THROW(llum::loadScene(dir / s.get<std::string>())) << s;
        }
        for (const json& e : (*f)["extras"])
            EXPECT_TRUE(fs::exists(dir / e.get<std::string>())) << e;
    }

    // docs/scenes/lecture, the lecture's scenes the web page lists, are the gallery's scene
    // files (`llum figures --size 320`): the same files, the same bytes of JSON but for the
    // image's size.
    const fs::path lecture =
        fs::path(LLUM_TEST_DATA_DIR) / ".." / ".." / "docs" / "scenes" / "lecture";
    std::set<std::string> written, kept;
    for (const auto& e : fs::directory_iterator(dir / "scenes"))
        written.insert(e.path().filename().string());
    for (const auto& e : fs::directory_iterator(lecture))
        kept.insert(e.path().filename().string());
    EXPECT_EQ(kept, written) << "docs/scenes/lecture is out of date: llum figures --size 320";
    for (const std::string& name : written) {
        if (!kept.count(name))
            continue;
        SCOPED_TRACE(name);
        json a = json::parse(readText(dir / "scenes" / name));
        json b = json::parse(readText(lecture / name));
        EXPECT_EQ(b["image"]["width"].get<int>(), a["image"]["width"].get<int>() * 320 / 128);
        for (json* j : {&a, &b}) {
            (*j)["image"].erase("width");
            (*j)["image"].erase("height");
        }
        EXPECT_EQ(a, b) << "docs/scenes/lecture is out of date: llum figures --size 320";
    }

    // Every caption names the shading mode and the normals of every scene in its figure, as
    // the scene files say them.
    for (const json& f : manifest["figures"]) {
        std::string caption = f["caption_en"].get<std::string>();
        std::transform(caption.begin(), caption.end(), caption.begin(),
                       [](unsigned char c) { return char(std::tolower(c)); });
        for (const json& sc : f["scenes"]) {
            const json scene = json::parse(readText(dir / sc.get<std::string>()));
            const std::string shading = scene.value("shading", "phong");
            const std::string named = shading == "none" ? "no lighting" : shading;
            EXPECT_NE(caption.find(named), std::string::npos)
                << f["name"] << " (" << sc << ") does not name " << named << ": " << caption;
            for (const json& o : scene["objects"]) {
                const std::string normals = o.value("normals", "vertex");
                EXPECT_NE(caption.find(normals + " normal"), std::string::npos)
                    << f["name"] << " (" << sc << ") does not name its " << normals
                    << " normals: " << caption;
            }
        }
    }

    // Flat vs Gouraud, on the same sphere with its smoothed vertex normals: flat lights each
    // face with its face normal (the lecture's flat), one colour per face, and the two
    // triangles of a quad (one plane) nearly alike. The provoking-vertex figure, flat with
    // "flat_normal": "provoking": one colour per triangle too, but the quad's two take it from
    // corners on different rows: stripes; the provoking vertices are marked there only.
    {
        const json& f = *figure(manifest, "flat-gouraud");
        ASSERT_EQ(f["panels"].size(), 2u);
        EXPECT_EQ(f["panels"][0]["label"], "flat\n(face N)");
        EXPECT_EQ(f["panels"][1]["label"], "Gouraud\nvertex N");
        const json& pv = *figure(manifest, "provoking-vertex");
        ASSERT_EQ(pv["panels"].size(), 2u);
        EXPECT_EQ(pv["panels"][0]["label"], "flat, vertex N\nprovoking: last");
        EXPECT_EQ(pv["panels"][1]["label"], "flat, vertex N\nprovoking: first");
        EXPECT_NE(pv["caption_en"].get<std::string>().find("provoking vertex"), std::string::npos);
        const llum::Image im = llum::readPng(dir / "flat-gouraud.png");
        const llum::Image pvIm = llum::readPng(dir / "provoking-vertex.png");
        const llum::Scene face = llum::loadScene(dir / "scenes/flat-gouraud-flat.json");
        const llum::Scene vertex = llum::loadScene(dir / "scenes/provoking-vertex-last.json");
        EXPECT_EQ(face.shading, llum::Shading::Flat);
        EXPECT_EQ(face.flatNormal, llum::FlatNormal::Face);
        EXPECT_EQ(face.objects[0].spec.normals, llum::NormalsMode::Vertex);
        EXPECT_EQ(vertex.flatNormal, llum::FlatNormal::Provoking);
        EXPECT_EQ(vertex.objects[0].spec.normals, llum::NormalsMode::Vertex);
        const auto sample = [](const llum::Image& p, glm::vec2 at) {
            return p.at(int(at.x), int(at.y));
        };
        // The two triangles of one quad of the sphere, (a, b, d) then (d, b, c) (Primitives.cpp):
        // they share the quad's diagonal b-d, b second in both.
        const auto quadSteps = [&](const llum::Image& panel, const llum::Scene& s) {
            std::vector<double> steps;
            const auto tris = frontTriangles(s, 30.0f);
            for (std::size_t i = 0; i + 1 < tris.size(); ++i) {
                if (glm::distance(tris[i][1], tris[i + 1][1]) > 1e-3f ||
                    glm::distance(tris[i][2], tris[i + 1][0]) > 1e-3f)
                    continue;
                const glm::vec2 ca = (tris[i][0] + tris[i][1] + tris[i][2]) / 3.0f,
                                cb = (tris[i + 1][0] + tris[i + 1][1] + tris[i + 1][2]) / 3.0f;
                steps.push_back(
                    std::abs(luminance(sample(panel, ca)) - luminance(sample(panel, cb))));
            }
            return steps;
        };
        const llum::Image facePanel = crop(im, f["panels"][0]),
                          vertexPanel = crop(pvIm, pv["panels"][0]);
        std::size_t faces = 0;
        for (const auto& t : frontTriangles(face, 30.0f)) {
            const glm::vec2 c = (t[0] + t[1] + t[2]) / 3.0f;
            // The centre and three points halfway to the corners: one colour.
            for (const glm::vec2& corner : t) {
                const glm::u8vec4 a = sample(facePanel, c),
                                  b = sample(facePanel, 0.5f * (c + corner));
                EXPECT_EQ(glm::ivec3(a), glm::ivec3(b)) << c.x << "," << c.y;
            }
            ++faces;
        }
        EXPECT_GT(faces, 20u);
        const std::vector<double> faceSteps = quadSteps(facePanel, face),
                                  vertexSteps = quadSteps(vertexPanel, vertex);
        ASSERT_GT(faceSteps.size(), 10u);
        ASSERT_EQ(faceSteps.size(), vertexSteps.size());
        double faceMean = 0.0, vertexMean = 0.0;
        for (std::size_t i = 0; i < faceSteps.size(); ++i) {
            faceMean += faceSteps[i] / double(faceSteps.size());
            vertexMean += vertexSteps[i] / double(vertexSteps.size());
        }
        EXPECT_LT(faceMean, 4.0);
        EXPECT_GT(vertexMean, 3.0 * faceMean + 4.0) << faceMean << " vs " << vertexMean;
        // The provoking vertices' marks (the cyan of Figures.cpp): in the provoking-vertex
        // figure only, and in different places for the last and the first vertex.
        const auto marks = [](const llum::Image& p) {
            std::size_t n = 0;
            for (int y = 0; y < p.height; ++y)
                for (int x = 0; x < p.width; ++x)
                    n += p.at(x, y) == glm::u8vec4(40, 230, 255, 255);
            return n;
        };
        EXPECT_EQ(marks(facePanel), 0u);
        EXPECT_GT(marks(vertexPanel), 20u);
        const llum::Image firstPanel = crop(pvIm, pv["panels"][1]);
        EXPECT_GT(marks(firstPanel), 20u);
        EXPECT_GT(llum::compareImages(vertexPanel, firstPanel, 0).meanDiff, 1.0);
        // Flat lit with face normals ("flat_normal": "face") on smoothed normals is the flat
        // of face normals, pixel for pixel.
        json asFace = json::parse(readText(dir / "scenes/flat-gouraud-flat.json"));
        asFace["objects"][0]["normals"] = "face";
        const fs::path faceScene = dir / "flat-face-normals.json";
        {
            std::ofstream out(faceScene);
            out << asFace.dump(2);
        }
        const fs::path faceImage = dir / "flat-face-normals.png";
        const RunResult fr = runLlum({"render", faceScene.string(), "-o", faceImage.string()});
        ASSERT_EQ(fr.status, 0) << fr.err;
        EXPECT_EQ(llum::readPng(faceImage).pixels, facePanel.pixels);
    }
    // Scene files a student can read: no float noise, and each reads back to its panel.
    for (const json& f : manifest["figures"])
        for (const json& sc : f["scenes"]) {
            const std::string text = readText(dir / sc.get<std::string>());
            EXPECT_EQ(longNumbers(text, 10), 0u) << sc << ":\n" << text;
            EXPECT_EQ(text.find("\"matrix\""), std::string::npos) << sc << ":\n" << text;
        }
    {
        const std::string bunny = readText(dir / "scenes/normals-bunny-face.json");
        EXPECT_NE(bunny.find("\"scale\""), std::string::npos) << bunny;
        const json& f = *figure(manifest, "flat-gouraud");
        const fs::path again = dir / "again.png";
        const RunResult rr = runLlum(
            {"render", (dir / "scenes/flat-gouraud-flat.json").string(), "-o", again.string()});
        ASSERT_EQ(rr.status, 0) << rr.err;
        const llum::Image panel = crop(llum::readPng(dir / "flat-gouraud.png"), f["panels"][0]);
        EXPECT_EQ(llum::readPng(again).pixels, panel.pixels);
    }
    // The page: headings with their accents, the closing questions answered.
    EXPECT_NE(index.find("<h2>Possible solució: discretitzar més</h2>"), std::string::npos);
    EXPECT_NE(index.find("il·luminació"), std::string::npos);
    EXPECT_NE(index.find("Conceptes i preguntes"), std::string::npos);
    ASSERT_EQ(manifest["answers"].size(), 6u);
    for (const json& a : manifest["answers"]) {
        EXPECT_NE(index.find(a["question"].get<std::string>()), std::string::npos) << a["question"];
        for (const json& im : a["images"])
            EXPECT_TRUE(fs::exists(dir / im.get<std::string>())) << im;
    }
    EXPECT_NE(index.find("this mode computes the colour at each fragment"), std::string::npos);
    EXPECT_NE(index.find("this mode computes the colour per vertex"), std::string::npos);

    // VS limitation: the per-fragment centre is brighter than the per-vertex one by what
    // SPEC §2 says: the centre lit itself vs the corners' colour interpolated (all four
    // corners are lit alike: the light and the eye are on the square's axis).
    {
        const json& f = *figure(manifest, "vs-limitation");
        const llum::Image im = llum::readPng(dir / "vs-limitation.png");
        const llum::Scene s = llum::loadScene(dir / "scenes/vs-limitation-phong.json");
        const double fsExpected = luminance(spec2(s, {0, 0, 0}));
        const double vsExpected = luminance(spec2(s, {1, 1, 0}));
        const double margin = fsExpected - vsExpected - 2 * PIXEL_FORMULA_TOLERANCE;
        ASSERT_GT(margin, 50.0) << "the scene should show the limitation";
        const llum::Image fsPanel = crop(im, f["panels"][0]), vsPanel = crop(im, f["panels"][1]);
        const double fsCentre = luminance(fsPanel.at(64, 64)),
                     vsCentre = luminance(vsPanel.at(64, 64));
        EXPECT_GE(fsCentre - vsCentre, margin) << fsCentre << " vs " << vsCentre;
        EXPECT_NEAR(vsCentre, vsExpected, 2.0);
        EXPECT_NEAR(fsCentre, fsExpected, 3.0); // the pixel centre is half a pixel off
    }
    // The light approaching: per fragment the point under it keeps at least its full diffuse
    // light (N.L = 1 there: Ia ka + If kd); per vertex the corners see it at a growing angle
    // and the centre darkens at every step.
    {
        const json& f = *figure(manifest, "light-approach");
        const llum::Image im = llum::readPng(dir / "light-approach.png");
        const std::size_t n = f["panels"].size() / 2;
        ASSERT_EQ(n, 5u);
        const llum::Scene s = llum::loadScene(dir / "scenes/light-approach-phong-0.10.json");
        const llum::Mesh& m = s.objects[0].mesh;
        const double diffuseOnly = luminance(s.ambient * m.ambient[0] + m.diffuse[0]);
        for (std::size_t i = 0; i < n; ++i) {
            const llum::Image fsPanel = crop(im, f["panels"][i]);
            double centre = 0.0; // the four pixels around the square's centre
            for (int y = 31; y <= 32; ++y)
                for (int x = 31; x <= 32; ++x)
                    centre = std::max(centre, luminance(fsPanel.at(x, y)));
            // 6 levels: a pixel centre is half a pixel off the point under the light.
            EXPECT_GE(centre, diffuseOnly - 6.0) << f["panels"][i]["label"];
            if (i > 0)
                EXPECT_LT(luminance(crop(im, f["panels"][n + i]).at(32, 32)),
                          luminance(crop(im, f["panels"][n + i - 1]).at(32, 32)));
        }
        // The animation: 17 frames (acTL), h from 2 down to 0.05. Its first frame, the still
        // image a PNG reader sees, is h = 2, the strip's first height: an FS and a VS panel
        // under the title, the strip's first two panels pixel for pixel.
        const std::string anim = readText(dir / "light-approach-anim.png");
        const std::size_t actl = anim.find("acTL");
        ASSERT_NE(actl, std::string::npos);
        ASSERT_GE(anim.size(), actl + 8);
        const auto byte = [&](std::size_t i) { return std::uint32_t(std::uint8_t(anim[i])); };
        EXPECT_EQ(
            byte(actl + 4) << 24 | byte(actl + 5) << 16 | byte(actl + 6) << 8 | byte(actl + 7), 17u)
            << "frames";
        EXPECT_NE(anim.find("fdAT"), std::string::npos);
        const llum::Image first = llum::readPng(dir / "light-approach-anim.png");
        const llum::Composite layout = llum::composePanels(
            {{llum::Image(64, 64), "FS"}, {llum::Image(64, 64), "VS"}}, "light at h=2.00", 0, 2);
        ASSERT_EQ(first.width, layout.image.width);
        ASSERT_EQ(first.height, layout.image.height);
        ASSERT_EQ(layout.panels.size(), 2u);
        for (std::size_t k = 0; k < 2; ++k) {
            const llum::PanelRect& at = layout.panels[k];
            const json rect = {
                {"x", at.x}, {"y", at.y}, {"width", at.width}, {"height", at.height}};
            EXPECT_EQ(crop(first, rect).pixels, crop(im, f["panels"][k * n]).pixels)
                << at.label << " of the first frame";
        }
    }
    // Discretitzar més: the error against per fragment strictly falls; each panel says its
    // error; the page shows the plot once.
    {
        const json& f = *figure(manifest, "subdivisions");
        const json& data = f["data"];
        ASSERT_EQ(data.size(), 6u);
        for (std::size_t i = 1; i < data.size(); ++i)
            EXPECT_LT(data[i]["mean_abs_error"].get<double>(),
                      data[i - 1]["mean_abs_error"].get<double>())
                << "subdivisions " << data[i]["subdivisions"];
        // The error measured here, independently: the panel against the FS panel.
        const llum::Image im = llum::readPng(dir / "subdivisions.png");
        const llum::Image reference = crop(im, f["panels"][6]);
        for (std::size_t i = 0; i < data.size(); ++i) {
            const double e = llum::compareImages(crop(im, f["panels"][i]), reference, 0).meanDiff;
            char label[64];
            std::snprintf(label, sizeof label, "VS %dx%d\nerror %.1f",
                          data[i]["subdivisions"].get<int>(), data[i]["subdivisions"].get<int>(),
                          e);
            EXPECT_EQ(f["panels"][i]["label"], label);
        }
        EXPECT_NE(readText(dir / "subdivisions-error.svg").find("<svg"), std::string::npos);
        EXPECT_EQ(index.find("subdivisions-error.png"), std::string::npos);
        const std::size_t svg = index.find("src=\"subdivisions-error.svg\"");
        ASSERT_NE(svg, std::string::npos);
        EXPECT_EQ(index.find("src=\"subdivisions-error.svg\"", svg + 1), std::string::npos);
    }
    // Face vs vertex normals, all lit per fragment: the inside changes, the silhouette does
    // not; the bunny is a close-up.
    {
        const json& f = *figure(manifest, "normals");
        for (const char* sc :
             {"normals-sphere-face", "normals-sphere-vertex", "normals-bunny-face"})
            EXPECT_EQ(llum::loadScene(dir / "scenes" / (std::string(sc) + ".json")).shading,
                      llum::Shading::Phong)
                << sc;
        EXPECT_EQ(f["panels"][4]["label"], "bunny (close-up)\nface N");
        const llum::Image im = llum::readPng(dir / "normals.png");
        ASSERT_EQ(f["panels"].size(), 6u) << "sphere, teapot and the bunny";
        for (std::size_t i = 0; i < f["panels"].size(); i += 2) {
            SCOPED_TRACE(f["panels"][i]["label"].get<std::string>());
            const llum::Image face = crop(im, f["panels"][i]),
                              vertex = crop(im, f["panels"][i + 1]);
            std::size_t silhouette = 0, inside = 0, changed = 0;
            for (int y = 0; y < face.height; ++y)
                for (int x = 0; x < face.width; ++x) {
                    silhouette += covered(face, x, y) != covered(vertex, x, y);
                    if (covered(face, x, y) && covered(vertex, x, y)) {
                        ++inside;
                        changed +=
                            std::abs(luminance(face.at(x, y)) - luminance(vertex.at(x, y))) > 2.0;
                    }
                }
            EXPECT_EQ(silhouette, 0u);
            EXPECT_GT(inside, 1000u);
            EXPECT_GT(double(changed) / double(inside), 0.2);
        }
    }
    // The model term by term: each term adds light.
    {
        const json& f = *figure(manifest, "model-terms");
        const llum::Image im = llum::readPng(dir / "model-terms.png");
        double prev = -1.0;
        for (const json& p : f["panels"]) {
            const llum::Image panel = crop(im, p);
            double sum = 0.0;
            for (int y = 0; y < panel.height; ++y)
                for (int x = 0; x < panel.width; ++x)
                    sum += luminance(panel.at(x, y));
            EXPECT_GT(sum, prev) << p["label"];
            prev = sum;
        }
    }
}

TEST(FiguresGLTest, WithoutTheRealModelTheNormalsFigureSaysSo) {
    const fs::path dir = freshDir("figures-no-model");
    const RunResult r = runLlum({"figures", "--out", dir.string(), "--size", "64"},
                                {"LLUM_REAL_MODEL=" + (dir / "missing.obj").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream mf(dir / "figures.json");
    const json manifest = json::parse(mf);
    const json& f = *figure(manifest, "normals");
    EXPECT_EQ(f["panels"].size(), 4u) << "sphere and teapot only";
    EXPECT_NE(f["caption_en"].get<std::string>().find("missing.obj is missing"), std::string::npos);
    EXPECT_EQ(f["data"]["real_model"], "");
    EXPECT_EQ(manifest["figures"].size(), 9u);
}

TEST(ExperimentGLTest, VsOrFsTellsLlumsOwnModesApart) {
    const fs::path dir = freshDir("vs-or-fs");
    const RunResult r = runLlum({"experiment", "vs-or-fs", "--out", dir.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("gouraud: per vertex\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("phong: per fragment\n"), std::string::npos) << r.out;
    // Sentences that say what was measured and what it means: phong's centre stays lit.
    EXPECT_NE(r.out.find("The centre pixel is never brighter than the brightest vertex pixel"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("brighter than the brightest vertex pixel at 4 of the 4 heights"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(r.out.find("goes darker"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir / "vs-or-fs-gouraud.png"));
    EXPECT_TRUE(fs::exists(dir / "vs-or-fs-phong.png"));
    const RunResult flat =
        runLlum({"experiment", "vs-or-fs", "--shading", "flat", "--out", dir.string()});
    ASSERT_EQ(flat.status, 0) << flat.err;
    EXPECT_NE(flat.out.find("flat: per vertex\n"), std::string::npos) << flat.out;
}

TEST(ExperimentGLTest, SmoothingMeasuresFacetedAndCurved) {
    const fs::path dir = freshDir("smoothing");
    const RunResult r = runLlum({"experiment", "smoothing", "--out", dir.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("cube"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("sphere"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("silhouette pixels that differ: 0 (the geometry is the same)"),
              std::string::npos)
        << r.out;
    // Smoothing removes the sphere's steps between facets: its largest step inside is smaller
    // with vertex normals than with face normals.
    double stepFace = 0.0, stepVertex = 0.0;
    const std::size_t sphere = r.out.find("sphere: ");
    ASSERT_NE(sphere, std::string::npos) << r.out;
    ASSERT_EQ(std::sscanf(r.out.c_str() + sphere,
                          "sphere: the largest brightness step between neighbouring pixels inside "
                          "it is %lf with face normals and %lf with vertex normals",
                          &stepFace, &stepVertex),
              2)
        << r.out;
    EXPECT_LT(stepVertex, stepFace) << r.out;
    // The figure: cube and sphere, face and vertex normals, two a row, 256 pixels a panel;
    // the cube's two panels differ (smoothed, its flat faces shade as if curved).
    const llum::Image fig = llum::readPng(dir / "smoothing.png");
    const llum::Image blank(256, 256);
    const llum::Composite layout = llum::composePanels(
        {{blank, "cube: face N"},
         {blank, "cube: vertex N"},
         {blank, "sphere: face N"},
         {blank, "sphere: vertex N"}},
        "Face vs vertex normals, lit per fragment (phong): faceted and curved", 2);
    ASSERT_EQ(fig.width, layout.image.width);
    ASSERT_EQ(fig.height, layout.image.height);
    const auto panel = [&](int k) {
        const llum::PanelRect& at = layout.panels[std::size_t(k)];
        return crop(fig,
                    json{{"x", at.x}, {"y", at.y}, {"width", at.width}, {"height", at.height}});
    };
    EXPECT_GT(llum::compareImages(panel(0), panel(1), 0).meanDiff, 0.0);
    EXPECT_GT(llum::compareImages(panel(2), panel(3), 0).meanDiff, 0.0);
    // Lit per fragment, the smoothed sphere keeps the highlight the faceted one has (per
    // vertex, Gouraud, it would lose it between its vertices: a lesson of its own).
    const auto brightest = [](const llum::Image& p) {
        double best = 0.0;
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x)
                best = std::max(best, luminance(p.at(x, y)));
        return best;
    };
    EXPECT_GT(brightest(panel(3)), 220.0);
    EXPECT_NEAR(brightest(panel(3)), brightest(panel(2)), 25.0);
    EXPECT_NE(r.out.find("lit per fragment: phong shading"), std::string::npos) << r.out;
}

TEST(ExperimentGLTest, BenchSweepCountsInvocationsAndFindsTheCrossover) {
    const fs::path dir = freshDir("sweep");
    const RunResult r =
        runLlum({"bench", "--sweep", "--quick", "--budget", "0.2", "--out", dir.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("crossover"), std::string::npos) << r.out;
    std::istringstream csv(readText(dir / "sweep.csv"));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line.rfind("resolution,triangles,vertices,shading,lights,frame_ms,", 0), 0u);
    int rows = 0;
    while (std::getline(csv, line)) {
        ++rows;
        std::vector<std::string> c;
        std::stringstream ls(line);
        for (std::string cell; std::getline(ls, cell, ',');)
            c.push_back(cell);
        // The last cell, phong's frame lit deferred beside the forward one, is empty for
        // gouraud and where the driver cannot (getline drops it).
        ASSERT_TRUE(c.size() == 17u || (c[3] == "phong" && c.size() == 18u)) << line;
        if (c.size() == 18u)
            EXPECT_GT(std::stod(c[17]), 0.0) << line;
        const int res = std::stoi(c[0]);
        const unsigned long long vertices = std::stoull(c[2]), vsQuery = std::stoull(c[6]),
                                 fsQuery = std::stoull(c[7]), pixels = std::stoull(c[11]);
        EXPECT_EQ(pixels, (unsigned long long)res * res) << "the grid fills the image";
        if (c[8] == "1") {
            // Every vertex is shaded at least once; every covered pixel gets a fragment.
            EXPECT_GE(vsQuery, vertices) << line;
            EXPECT_GE(fsQuery, pixels) << line;
        }
        // The cell's interleaved rounds: at least the 6 a 95% interval of the median needs,
        // the median inside its interval.
        const double median = std::stod(c[12]), low = std::stod(c[13]), high = std::stod(c[14]);
        EXPECT_GE(std::stoi(c[16]), 6) << line;
        EXPECT_GE(std::stod(c[15]), 0.95) << line;
        EXPECT_LE(low, median) << line;
        EXPECT_LE(median, high) << line;
    }
    EXPECT_EQ(rows, 2 * 3 * 2 * 2); // resolutions x meshes x light counts x modes
    // The PNG is the SVG's plot drawn into an image: 640x400, and each of the SVG's series in
    // its colour (at least its 10x10 legend square).
    const std::string svg = readText(dir / "sweep.svg");
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    const llum::Image plot = llum::readPng(dir / "sweep.png");
    EXPECT_EQ(plot.width, 640);
    EXPECT_EQ(plot.height, 400);
    int series = 0;
    for (std::size_t at = svg.find("<polyline"); at != std::string::npos;
         at = svg.find("<polyline", at + 1)) {
        ++series;
        const std::size_t colour = svg.find("stroke=\"#", at);
        ASSERT_NE(colour, std::string::npos);
        const std::string hex = svg.substr(colour + 9, 6);
        const unsigned rgb = unsigned(std::stoul(hex, nullptr, 16));
        const glm::u8vec4 c(rgb >> 16, (rgb >> 8) & 255, rgb & 255, 255);
        int pixels = 0;
        for (int y = 0; y < plot.height; ++y)
            for (int x = 0; x < plot.width; ++x)
                pixels += plot.at(x, y) == c;
        EXPECT_GE(pixels, 100) << "#" << hex;
    }
    EXPECT_GE(series, 2);
    const RunResult bad = runLlum({"bench", "--sweep", "model.obj"});
    EXPECT_EQ(bad.status, 2) << bad.err;
}

// A doc that states a value is checked against the code's value: docs/scene-format.md's
// description of the built-in default scene is read and compared with defaultScene().
#include "llum/SceneLoader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

const std::filesystem::path ROOT = std::filesystem::path(LLUM_TEST_DATA_DIR) / ".." / "..";

std::string readDoc(const char* name) {
    std::ifstream in(ROOT / "docs" / name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string defaultSceneSection() {
    const std::string doc = readDoc("scene-format.md");
    const std::size_t start = doc.find("## The built-in default scene");
    const std::size_t end = doc.find("\n## ", start + 1);
    if (start == std::string::npos)
        return {};
    std::string section = doc.substr(start, end - start);
    for (char& c : section)
        if (c == '\n')
            c = ' ';
    return section;
}

// The three numbers of the first "(x, y, z)" after `lead` in `text`.
glm::vec3 vectorAfter(const std::string& text, const std::string& lead) {
    const std::regex re(lead + R"(\s*\(\s*(-?[0-9.]+),\s*(-?[0-9.]+),\s*(-?[0-9.]+)\))");
    std::smatch m;
    if (!std::regex_search(text, m, re))
        throw std::runtime_error("docs/scene-format.md: no \"" + lead + " (x, y, z)\"");
    return {std::stof(m[1]), std::stof(m[2]), std::stof(m[3])};
}

void expectVec(glm::vec3 doc, glm::vec3 code, const char* what) {
    for (int i = 0; i < 3; ++i)
        EXPECT_FLOAT_EQ(doc[i], code[i]) << what << " component " << i;
}

} // namespace

TEST(Docs, TheDefaultSceneIsDescribedWithTheCodesValues) {
    const std::string section = defaultSceneSection();
    ASSERT_FALSE(section.empty()) << "docs/scene-format.md has no default scene section";
    const llum::Scene scene = llum::defaultScene();
    ASSERT_EQ(scene.lights.size(), 1u);
    expectVec(vectorAfter(section, "world space at"), scene.lights[0].position, "light");
    expectVec(vectorAfter(section, "camera at"), scene.camera.eye, "camera eye");
    expectVec(vectorAfter(section, "looking at"), scene.camera.target, "camera target");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(section, m, std::regex(R"(`fovy` ([0-9.]+))")));
    EXPECT_FLOAT_EQ(std::stof(m[1]), scene.camera.fovy);
    ASSERT_TRUE(std::regex_search(section, m, std::regex(R"(ambient ([0-9.]+))")));
    EXPECT_FLOAT_EQ(std::stof(m[1]), scene.ambient.x);
    EXPECT_NE(section.find(std::string("`") + llum::toString(scene.shading) + "`"),
              std::string::npos)
        << llum::toString(scene.shading);
}

TEST(Docs, TheArchitectureNamesEveryPublicHeader) {
    const std::string doc = readDoc("architecture.md");
    ASSERT_FALSE(doc.empty());
    int headers = 0;
    for (const auto& e : std::filesystem::directory_iterator(ROOT / "include" / "llum")) {
        if (e.path().extension() != ".h")
            continue;
        ++headers;
        EXPECT_NE(doc.find("| " + e.path().filename().string() + " |"), std::string::npos)
            << e.path().filename() << " is not in docs/architecture.md's table of headers";
    }
    EXPECT_GT(headers, 20);
}

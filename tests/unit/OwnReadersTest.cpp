// llum's own PLY, OFF and STL readers (src/io/PlyReader.cpp, OffReader.cpp, StlReader.cpp:
// the page's readers) against Assimp's (importModel, natively), file by file: the same mesh,
// corner by corner and bit for bit. And hostile inputs: each a ParseError naming the file and
// where in it.
#include "TestData.h"
#include "io/Readers.h"
#include "llum/core/Error.h"
#include "llum/io/ModelImport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;
using namespace llum;

namespace {

std::string lowerExtension(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

ImportedModel readOwn(const fs::path& path) {
    const std::string ext = lowerExtension(path);
    ImportedModel m = ext == ".ply"   ? io::readPly(path)
                      : ext == ".off" ? io::readOff(path)
                                      : io::readStl(path);
    m.mesh.validate(path.string()); // as importModel does after either reader
    return m;
}

// Every PLY, OFF and STL file of assimp-testmodels and tests/data.
std::vector<std::string> modelFiles() {
    std::vector<std::string> files;
    for (const fs::path dir :
         {fs::path("/usr/share/assimp/models/PLY"), fs::path("/usr/share/assimp/models/OFF"),
          fs::path("/usr/share/assimp/models/STL"), fs::path(LLUM_TEST_DATA_DIR)}) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            const std::string ext = lowerExtension(entry.path());
            if (entry.is_regular_file() && (ext == ".ply" || ext == ".off" || ext == ".stl"))
                files.push_back(entry.path().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// At most one unit in the last place apart, coordinate by coordinate.
bool withinOneUlp(const glm::vec3& a, const glm::vec3& b) {
    for (int k = 0; k < 3; ++k)
        if (a[k] != b[k] && std::nextafter(a[k], b[k]) != b[k])
            return false;
    return true;
}

// Numbers written as text (ascii PLY, OFF, ASCII STL), as opposed to binary floats.
bool isText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string head(512, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    const std::string ext = lowerExtension(path);
    if (ext == ".off")
        return true;
    if (ext == ".ply")
        return head.find("format ascii") != std::string::npos;
    return head.rfind("solid", 0) == 0 &&
           std::all_of(head.begin(), head.end(), [](unsigned char c) {
               return c == '\n' || c == '\r' || c == '\t' || (c >= 32 && c < 127);
           });
}

// Files Assimp reads that llum's readers refuse, and why.
const char* refusedByLlum(const fs::path& path) {
    if (path == "/usr/share/assimp/models/OFF/invalid.off")
        return "its faces have 0, 220 and 4 vertices of 3 (Assimp makes two triangles of "
               "vertex 0 out of them)";
    return nullptr;
}

std::string show(const glm::vec3& v) {
    std::ostringstream out;
    out.precision(9);
    out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

std::string testName(const testing::TestParamInfo<std::string>& info) {
    std::string name = fs::path(info.param).parent_path().filename().string() + "_" +
                       fs::path(info.param).filename().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    return name;
}

class OwnReadersVsAssimp : public testing::TestWithParam<std::string> {};

} // namespace

// The same mesh from both readers: triangle count, every corner's position, normal and colour
// (kd, ka) bit for bit, in order, and the same vertices (both join vertices equal bit for bit,
// in the file's order), hence the same indices. Both fan polygons from their first corner
// (Assimp's triangulation does so for convex quads, the only polygons here), so no file needs
// comparing as a set of triangles. One exception, measured: numbers written as text. llum
// reads them with strtof, correctly rounded; Assimp's fast_atof is not, and is one unit in
// the last place off for some (sphereWithHole.stl's "1.88823": the float nearest is
// 1.88822997, Assimp gives 1.88823009; OwnReaders.TextNumbersAreCorrectlyRounded). There a
// coordinate may differ by one ulp, and no more.
TEST_P(OwnReadersVsAssimp, SameMeshCornerByCorner) {
    const fs::path path = GetParam();
    ImportedModel assimp;
    try {
        assimp = importModel(path);
    } catch (const Error& e) {
        std::string own = "reads it";
        try {
            readOwn(path);
        } catch (const Error& f) {
            own = std::string("says ") + f.what();
        }
        GTEST_SKIP() << "Assimp rejects it: " << e.what() << "; llum's reader " << own;
    }
    ImportedModel own;
    if (const char* why = refusedByLlum(path)) {
        EXPECT_THROW(readOwn(path), ParseError) << why;
        return;
    }
    try {
        own = readOwn(path);
    } catch (const Error& e) {
        FAIL() << "llum's reader rejects what Assimp reads: " << e.what();
    }
    const bool text = isText(path);
    const Mesh& a = assimp.mesh;
    const Mesh& b = own.mesh;
    ASSERT_EQ(b.triangleCount(), a.triangleCount());
    EXPECT_EQ(own.hasFileNormals, assimp.hasFileNormals);
    EXPECT_EQ(own.hasVertexColors, assimp.hasVertexColors);
    EXPECT_EQ(own.hasFileMaterials, assimp.hasFileMaterials);
    ASSERT_EQ(b.normals.size() == b.vertexCount(), a.normals.size() == a.vertexCount());
    std::size_t differing = 0, ulpApart = 0;
    for (std::size_t i = 0; i < a.indices.size() && differing < 5; ++i) {
        const std::uint32_t va = a.indices[i], vb = b.indices[i];
        const auto close = [&](const glm::vec3& x, const glm::vec3& y) {
            if (sameBits(x, y))
                return true;
            ulpApart += text && withinOneUlp(x, y);
            return text && withinOneUlp(x, y);
        };
        bool same = close(a.positions[va], b.positions[vb]);
        if (assimp.hasFileNormals)
            same = same && close(a.normals[va], b.normals[vb]);
        same = same && sameBits(a.diffuse[va], b.diffuse[vb]) &&
               sameBits(a.ambient[va], b.ambient[vb]) && sameBits(a.specular[va], b.specular[vb]) &&
               a.shininess[va] == b.shininess[vb];
        if (!same) {
            ++differing;
            ADD_FAILURE() << "corner " << i << " (triangle " << i / 3 << "): Assimp "
                          << show(a.positions[va]) << " kd " << show(a.diffuse[va])
                          << (assimp.hasFileNormals ? " n " + show(a.normals[va]) : "") << ", llum "
                          << show(b.positions[vb]) << " kd " << show(b.diffuse[vb])
                          << (own.hasFileNormals ? " n " + show(b.normals[vb]) : "");
        }
    }
    EXPECT_EQ(b.vertexCount(), a.vertexCount());
    EXPECT_EQ(b.indices, a.indices) << "the same corners, joined into other vertices";
    for (const std::string& note : assimp.notes)
        EXPECT_NE(std::find(own.notes.begin(), own.notes.end(), note), own.notes.end()) << note;
    if (ulpApart > 0)
        std::cout << path.string() << ": " << ulpApart << " corner values of " << a.indices.size()
                  << " one ulp from Assimp's\n";
}

INSTANTIATE_TEST_SUITE_P(ModelFiles, OwnReadersVsAssimp, testing::ValuesIn(modelFiles()), testName);

// The files above come from assimp-testmodels where it is installed: without it the suite
// holds only tests/data's few, so this says so (a failure in CI).
TEST(OwnReadersVsAssimpFiles, AssimpTestmodelsIsThere) {
    for (const char* dir : {"/usr/share/assimp/models/PLY", "/usr/share/assimp/models/OFF",
                            "/usr/share/assimp/models/STL"})
        LLUM_REQUIRE_TEST_DATA(dir, "assimp-testmodels");
}

namespace {

fs::path scratchFile(const std::string& name, const std::string& bytes) {
    const fs::path dir = fs::path(LLUM_TEST_OUT_DIR) / "OwnReadersTest";
    fs::create_directories(dir);
    const fs::path path = dir / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// The message of the ParseError llum's reader throws ("" when it reads the file).
std::string ownError(const fs::path& path) {
    try {
        readOwn(path);
    } catch (const ParseError& e) {
        return e.what();
    }
    return "";
}

template <typename T> std::string bytesOf(T value) {
    std::string out(sizeof value, '\0');
    std::memcpy(out.data(), &value, sizeof value);
    return out;
}

std::string bigEndian(std::string bytes) {
    std::reverse(bytes.begin(), bytes.end());
    return bytes;
}

const std::string TRIANGLE_HEADER = "element vertex 3\nproperty float x\nproperty float y\n"
                                    "property float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n";

// The triangle (0,0,0) (1,0,0) (0,1,0) as binary PLY rows.
std::string triangleBody(bool big) {
    std::string body;
    for (float f : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f})
        body += big ? bigEndian(bytesOf(f)) : bytesOf(f);
    body += '\3';
    for (std::int32_t i : {0, 1, 2})
        body += big ? bigEndian(bytesOf(i)) : bytesOf(i);
    return body;
}

void expectTriangle(const Mesh& m) {
    ASSERT_EQ(m.triangleCount(), 1u);
    EXPECT_EQ(m.positions[m.indices[0]], glm::vec3(0, 0, 0));
    EXPECT_EQ(m.positions[m.indices[1]], glm::vec3(1, 0, 0));
    EXPECT_EQ(m.positions[m.indices[2]], glm::vec3(0, 1, 0));
}

#define EXPECT_CONTAINS(text, part)                                                                \
    EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

} // namespace

// No file of assimp-testmodels is big-endian: a hand-written one, against hand values.
TEST(OwnReaders, BinaryBigEndianPly) {
    const fs::path p = scratchFile("big.ply", "ply\nformat binary_big_endian 1.0\n" +
                                                  TRIANGLE_HEADER + triangleBody(true));
    expectTriangle(readOwn(p).mesh);
    const fs::path q = scratchFile("little.ply", "ply\nformat binary_little_endian 1.0\n" +
                                                     TRIANGLE_HEADER + triangleBody(false));
    expectTriangle(readOwn(q).mesh);
}

// A pentagon is fanned from its first corner: (0 1 2) (0 2 3) (0 3 4); unknown elements and
// properties (a list among them) are skipped by their declared sizes, and named in notes.
TEST(OwnReaders, PlyFanAndSkippedProperties) {
    const fs::path p = scratchFile("pentagon.ply", "ply\nformat ascii 1.0\n"
                                                   "element vertex 5\nproperty float x\n"
                                                   "property float y\nproperty float z\n"
                                                   "property uchar red\nproperty uchar green\n"
                                                   "property uchar blue\nproperty float s\n"
                                                   "element face 1\n"
                                                   "property list uchar int vertex_indices\n"
                                                   "property list uchar float weights\n"
                                                   "element edge 1\nproperty int v1\n"
                                                   "end_header\n"
                                                   "0 0 0 255 0 0 0.5\n1 0 0 0 255 0 0.5\n"
                                                   "2 1 0 0 0 255 0.5\n1 2 0 51 51 51 0.5\n"
                                                   "0 1 0 0 0 0 0.5\n"
                                                   "5 0 1 2 3 4 2 0.25 0.75\n7\n");
    const ImportedModel m = readOwn(p);
    ASSERT_EQ(m.mesh.triangleCount(), 3u);
    const std::vector<glm::vec3> corners = {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}, {0, 0, 0}, {2, 1, 0},
                                            {1, 2, 0}, {0, 0, 0}, {1, 2, 0}, {0, 1, 0}};
    for (std::size_t i = 0; i < corners.size(); ++i)
        EXPECT_EQ(m.mesh.positions[m.mesh.indices[i]], corners[i]) << "corner " << i;
    EXPECT_TRUE(m.hasVertexColors);
    EXPECT_EQ(m.mesh.diffuse[m.mesh.indices[5]], glm::vec3(0.2f)); // 51/255
    EXPECT_EQ(m.mesh.diffuse[m.mesh.indices[1]], glm::vec3(0, 1, 0));
    const std::string notes = [&] {
        std::string all;
        for (const std::string& n : m.notes)
            all += n + "\n";
        return all;
    }();
    EXPECT_CONTAINS(notes, "pentagon.ply: its texture coordinates are not used");
    EXPECT_CONTAINS(notes, "pentagon.ply: its face property weights is not used");
    EXPECT_CONTAINS(notes, "pentagon.ply: its element edge is not used");
}

// NOFF and COFF, which Assimp does not read: hand values (COFF's integers are 0-255).
TEST(OwnReaders, NoffAndCoff) {
    const ImportedModel n = readOwn(
        scratchFile("n.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0.6 0 0.8\n3 0 1 2\n"));
    ASSERT_TRUE(n.hasFileNormals);
    expectTriangle(n.mesh);
    EXPECT_EQ(n.mesh.normals[n.mesh.indices[2]], glm::vec3(0.6f, 0, 0.8f));
    const ImportedModel c =
        readOwn(scratchFile("c.off", "COFF\n# colours\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 0.5 0 1\n"
                                     "0 1 0 0 0 51 255\n3 0 1 2 1 1 1\n"));
    ASSERT_TRUE(c.hasVertexColors);
    expectTriangle(c.mesh);
    EXPECT_EQ(c.mesh.diffuse[c.mesh.indices[0]], glm::vec3(1, 0, 0));
    EXPECT_EQ(c.mesh.diffuse[c.mesh.indices[1]], glm::vec3(0, 0.5f, 0));
    EXPECT_EQ(c.mesh.diffuse[c.mesh.indices[2]], glm::vec3(0, 0, 0.2f));
    ASSERT_EQ(c.notes.size(), 1u);
    EXPECT_CONTAINS(c.notes[0], "c.off: its face colours are not used");
}

// "1.88823" (sphereWithHole.stl) is nearest to the float 1.88822997 (Python:
// struct.unpack('f', struct.pack('f', 1.88823))); Assimp reads 1.88823009.
TEST(OwnReaders, TextNumbersAreCorrectlyRounded) {
    const ImportedModel m = readOwn(
        scratchFile("round.off", "OFF\n3 1 0\n1.88823 0 0\n0 1.515251 0\n0 0 1\n3 0 1 2\n"));
    EXPECT_EQ(m.mesh.positions[0].x, 1.88822997f);
    EXPECT_EQ(m.mesh.positions[1].y, 1.51525104f);
}

// A binary STL whose header starts with "solid" (as some exporters write it): its size says
// binary. Two facets sharing an edge and a normal share two vertices.
TEST(OwnReaders, BinaryStlThatSaysSolid) {
    std::string bytes = "solid but binary";
    bytes.resize(80, ' ');
    bytes += bytesOf(std::uint32_t(2));
    const float facets[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                                 {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 0}};
    for (const auto& f : facets) {
        for (float v : f)
            bytes += bytesOf(v);
        bytes += std::string(2, '\0');
    }
    const ImportedModel m = readOwn(scratchFile("binary.stl", bytes));
    ASSERT_EQ(m.mesh.triangleCount(), 2u);
    EXPECT_EQ(m.mesh.vertexCount(), 4u);
    EXPECT_TRUE(m.hasFileNormals);
    EXPECT_EQ(m.mesh.positions[m.mesh.indices[4]], glm::vec3(1, 1, 0));
}

TEST(OwnReadersHostile, TruncatedBinaryPlyNamesTheByte) {
    const std::string header = "ply\nformat binary_little_endian 1.0\n" + TRIANGLE_HEADER;
    std::string body = triangleBody(false);
    body.resize(body.size() - 3); // the last index cut short
    EXPECT_CONTAINS(ownError(scratchFile("cut.ply", header + body)),
                    "cut.ply: byte " + std::to_string(header.size() + 37) +
                        ": face 0: a list of 3 items, more than the rest of the file holds");
    body.resize(20); // inside vertex 1: the header's counts say so before anything is read
    EXPECT_CONTAINS(ownError(scratchFile("cut-vertex.ply", header + body)),
                    "cut-vertex.ply: the header declares 3 vertex elements, but only 20 bytes");
    // A property after the list: the file ends inside a row.
    const std::string withFlag = "ply\nformat binary_little_endian 1.0\n" + TRIANGLE_HEADER;
    std::string flagged = withFlag;
    flagged.insert(flagged.find("end_header"), "property int flag\n");
    EXPECT_CONTAINS(ownError(scratchFile("cut-row.ply", flagged + triangleBody(false) + "\1")),
                    "cut-row.ply: byte " + std::to_string(flagged.size() + 49) +
                        ": the file ends inside face 0 (truncated)");
}

// Refused from the header, before anything is allocated: 4e9 vertices, and 100M (which llum
// would read) on a body of a few bytes.
TEST(OwnReadersHostile, HugeDeclaredCountsAreRefusedBeforeAllocating) {
    const std::string e = ownError(scratchFile(
        "huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                    "property float x\nproperty float y\nproperty float z\nend_header\n" +
                        triangleBody(false)));
    EXPECT_CONTAINS(e, "huge.ply: the header declares 4000000000 vertex elements");
    const std::string f = ownError(scratchFile(
        "many.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\n"
                    "property float x\nproperty float y\nproperty float z\nend_header\n" +
                        triangleBody(false)));
    EXPECT_CONTAINS(f, "many.ply: the header declares 100000000 vertex elements, but only 49 "
                       "bytes");
    const std::string g = ownError(scratchFile("many.off", "OFF\n100000000 1 0\n0 0 0\n"));
    EXPECT_CONTAINS(g, "many.off: the header declares 100000000 vertices");
    std::string stl(80, ' ');
    stl += bytesOf(std::uint32_t(4000000000u));
    EXPECT_CONTAINS(ownError(scratchFile("many.stl", stl)),
                    "many.stl: the header declares 4000000000 triangles");
}

TEST(OwnReadersHostile, AbsurdListSizeIsRefused) {
    const std::string header = "ply\nformat binary_little_endian 1.0\n" + TRIANGLE_HEADER;
    std::string body = triangleBody(false).substr(0, 36);
    body += '\xff'; // 255 indices, of which the file holds none
    const std::string e = ownError(scratchFile("list.ply", header + body));
    EXPECT_CONTAINS(e, "list.ply: byte " + std::to_string(header.size() + 37) +
                           ": face 0: a list of 255 items, more than the rest");
}

TEST(OwnReadersHostile, NanAndInfinityNameTheLine) {
    EXPECT_CONTAINS(ownError(scratchFile("nan.ply", "ply\nformat ascii 1.0\n" + TRIANGLE_HEADER +
                                                        "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")),
                    "nan.ply:11: 'nan' is not a finite number (vertex 1)");
    EXPECT_CONTAINS(
        ownError(scratchFile("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 -inf 0\n3 0 1 2\n")),
        "inf.off:5: '-inf' is not a finite number (vertex 2)");
    EXPECT_CONTAINS(ownError(scratchFile("nan.stl", "solid s\nfacet normal 0 0 1\nouter loop\n"
                                                    "vertex 0 0 0\nvertex NaN 0 0\n")),
                    "nan.stl:5: 'NaN' is not a finite number (triangle 0)");
    const std::string header = "ply\nformat binary_little_endian 1.0\n" + TRIANGLE_HEADER;
    std::string body = triangleBody(false);
    const float inf = std::numeric_limits<float>::infinity();
    std::memcpy(body.data() + 16, &inf, 4); // vertex 1's y
    EXPECT_CONTAINS(ownError(scratchFile("inf.ply", header + body)),
                    "inf.ply: byte " + std::to_string(header.size() + 12) +
                        ": vertex 1 has a coordinate that is not a finite number");
}

TEST(OwnReadersHostile, IndexOutOfRangeAndShortFaces) {
    EXPECT_CONTAINS(ownError(scratchFile("index.ply", "ply\nformat ascii 1.0\n" + TRIANGLE_HEADER +
                                                          "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")),
                    "index.ply:13: face 0 refers to vertex 3, of 3 (0 to 2)");
    EXPECT_CONTAINS(ownError(scratchFile("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n"
                                                      "3 0 -1 2\n")),
                    "index.off:6: face 0 refers to vertex -1, of 3 (0 to 2)");
    EXPECT_CONTAINS(ownError(scratchFile("two.ply", "ply\nformat ascii 1.0\n" + TRIANGLE_HEADER +
                                                        "0 0 0\n1 0 0\n0 1 0\n2 0 1\n")),
                    "two.ply:13: face 0 has 2 vertices: a face needs at least 3");
    EXPECT_CONTAINS(ownError(scratchFile("two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n")),
                    "two.off:6: face 0 has 2 vertices: a face needs at least 3");
}

TEST(OwnReadersHostile, EmptyAndTruncatedFilesNameTheFile) {
    EXPECT_CONTAINS(ownError(scratchFile("empty.ply", "")), "empty.ply:1: not a PLY file (empty)");
    EXPECT_CONTAINS(ownError(scratchFile("empty.off", "")), "empty.off:1: not an OFF file (empty)");
    EXPECT_CONTAINS(ownError(scratchFile("empty.stl", "")),
                    "empty.stl: 0 bytes: too short for a binary STL");
    EXPECT_CONTAINS(
        ownError(scratchFile("header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n")),
        "header.ply:4: the header has no end_header line (truncated)");
    EXPECT_CONTAINS(ownError(scratchFile("short.ply", "ply\nformat ascii 1.0\n" + TRIANGLE_HEADER +
                                                          "0 0 0\n1 0 0\n0 1\n3 0 1 2\n")),
                    "short.ply:12: vertex 2: fewer numbers than the header declares");
    EXPECT_CONTAINS(ownError(scratchFile("long.ply", "ply\nformat ascii 1.0\n" + TRIANGLE_HEADER +
                                                         "0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n")),
                    "long.ply:11: vertex 1 has more numbers than the header declares");
    EXPECT_CONTAINS(ownError(scratchFile("counts.off", "OFF\n3 1 0 9\n0 0 0\n")),
                    "counts.off:2: the counts line has more than three numbers");
    EXPECT_CONTAINS(ownError(scratchFile("cut.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n")),
                    "cut.off: the header declares 1 faces, but only 0 bytes");
    EXPECT_CONTAINS(ownError(scratchFile("cut2.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n"
                                                     "3 0 1 2\n")),
                    "cut2.off:7: the file ends before face 1 of 2 (truncated)");
    EXPECT_CONTAINS(ownError(scratchFile("cut.stl", "solid s\nfacet normal 0 0 1\nouter loop\n"
                                                    "vertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                                                    "endloop\nendfacet\n")),
                    "cut.stl:9: the file ends inside a solid (no 'endsolid': truncated)");
    std::string stl(80, ' ');
    stl += bytesOf(std::uint32_t(2)) + std::string(60, '\0');
    EXPECT_CONTAINS(ownError(scratchFile("cut-binary.stl", stl)),
                    "cut-binary.stl: the header declares 2 triangles, but only 60 bytes");
}

TEST(OwnReadersHostile, MalformedPlyHeadersNameTheLine) {
    EXPECT_CONTAINS(ownError(scratchFile("count.ply", "ply\nformat ascii 1.0\nelement vertex -3\n"
                                                      "end_header\n")),
                    "count.ply:3: an element count must be a non-negative integer");
    EXPECT_CONTAINS(ownError(scratchFile("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                                     "property half x\nend_header\n")),
                    "type.ply:4: unknown property type 'half'");
    EXPECT_CONTAINS(ownError(scratchFile("format.ply", "ply\nformat binary_middle_endian 1.0\n"
                                                       "end_header\n")),
                    "format.ply:2: unknown format 'binary_middle_endian'");
    EXPECT_CONTAINS(ownError(scratchFile("noply.ply", "PLY\nformat ascii 1.0\nend_header\n")),
                    "noply.ply:1: not a PLY file (the first line is not 'ply')");
}

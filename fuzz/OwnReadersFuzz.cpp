// llum's own PLY, OFF and STL readers (the page's; src/io/PlyReader.cpp, OffReader.cpp,
// StlReader.cpp), the first byte picking which: either one llum::Error naming the file, or a
// mesh that Mesh::validate accepts and whose smoothed normals are finite and unit.
#include "FuzzUtil.h"

#include "io/Readers.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1)
        return 0;
    static const char* const NAMES[] = {"model.ply", "model.off", "model.stl"};
    const int format = data[0] % 3;
    const auto path = llum::fuzz::writeInput(data + 1, size - 1, NAMES[format]);
    try {
        llum::ImportedModel model = format == 0   ? llum::io::readPly(path)
                                    : format == 1 ? llum::io::readOff(path)
                                                  : llum::io::readStl(path);
        model.mesh.validate(path.string());
        llum::Mesh smooth = model.mesh;
        llum::computeVertexNormals(smooth, llum::Weighting::Angle);
        for (const glm::vec3& n : smooth.normals)
            if (!std::isfinite(n.x + n.y + n.z) ||
                std::abs(std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z) - 1.0f) > 1e-3f)
                std::abort();
    } catch (const llum::Error& e) {
        if (!std::strstr(e.what(), NAMES[format])) // every message names the file
            std::abort();
    }
    return 0;
}

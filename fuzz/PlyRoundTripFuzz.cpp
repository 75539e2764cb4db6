// OBJ in (vertex colours included: `v x y z r g b`), smoothed normals, binary PLY out (llum
// normals -o x.ply), read back through Assimp: positions and normals must come back bit for
// bit, corner by corner, and the triangle count must match.
#include "FuzzUtil.h"

#include "llum/core/Error.h"
#include "llum/io/MeshExport.h"
#include "llum/io/ModelImport.h"

#include <cstdlib>
#include <cstring>
#include <optional>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::optional<llum::Mesh> input = llum::fuzz::smoothedObj(data, size);
    if (!input)
        return 0;
    const llum::Mesh& mesh = *input;
    const auto out = llum::fuzz::scratchFolder() / "out.ply";
    llum::writeMesh(mesh, out);
    llum::ImportedModel back;
    try {
        back = llum::importModel(out);
    } catch (const llum::Error&) {
        std::abort(); // llum must read what it writes
    }
    if (!back.hasFileNormals || back.mesh.triangleCount() != mesh.triangleCount())
        std::abort();
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const glm::vec3& a = mesh.positions[mesh.indices[i]];
        const glm::vec3& b = back.mesh.positions[back.mesh.indices[i]];
        const glm::vec3& na = mesh.normals[mesh.indices[i]];
        const glm::vec3& nb = back.mesh.normals[back.mesh.indices[i]];
        if (std::memcmp(&a, &b, sizeof a) != 0 || std::memcmp(&na, &nb, sizeof na) != 0)
            std::abort();
    }
    return 0;
}

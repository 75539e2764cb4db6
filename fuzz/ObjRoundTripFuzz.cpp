// OBJ in, smoothed normals, OBJ out (llum normals), read back: the positions must come back
// bit for bit, the triangle count must match and the normals must stay within rounding.
#include "FuzzUtil.h"

#include "llum/core/Error.h"
#include "llum/io/ModelImport.h"
#include "llum/io/ObjExport.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::optional<llum::Mesh> input = llum::fuzz::smoothedObj(data, size);
    if (!input)
        return 0;
    const llum::Mesh& mesh = *input;
    const auto out = llum::fuzz::scratchFolder() / "out.obj";
    llum::writeObj(mesh, out);
    llum::Mesh back;
    try {
        back = llum::importModel(out).mesh;
    } catch (const llum::Error&) {
        std::abort(); // llum must read what it writes
    }
    if (back.triangleCount() != mesh.triangleCount())
        std::abort();
    for (std::size_t i = 0; i < mesh.indices.size(); ++i) {
        const glm::vec3& a = mesh.positions[mesh.indices[i]];
        const glm::vec3& b = back.positions[back.indices[i]];
        if (std::memcmp(&a, &b, sizeof a) != 0 && !(a == b)) // -0 and 0 may swap
            std::abort();
        const glm::vec3 d = mesh.normals[mesh.indices[i]] - back.normals[back.indices[i]];
        if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) > 1e-6f)
            std::abort();
    }
    return 0;
}

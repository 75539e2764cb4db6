// A model file in, as llum reads it: import (llum's OBJ reader or Assimp, chosen by the
// first byte's extension), welding, vertex normals under each weighting and the flat
// expansion. Either one llum::Error, or a mesh whose normals are all finite and unit.
#include "FuzzUtil.h"

#include "llum/core/Error.h"
#include "llum/core/Normals.h"
#include "llum/io/ModelImport.h"

#include <cmath>
#include <cstdlib>

namespace {

void checkNormals(const llum::Mesh& m) {
    if (m.normals.size() != m.vertexCount())
        std::abort();
    for (const glm::vec3& n : m.normals) {
        const float len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
        if (!std::isfinite(len) || std::abs(len - 1.0f) > 1e-3f)
            std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const char* const EXTENSIONS[] = {"obj", "ply", "stl", "off", "gltf", "glb", "3ds"};
    if (size < 1)
        return 0;
    const char* ext = EXTENSIONS[data[0] % (sizeof EXTENSIONS / sizeof *EXTENSIONS)];
    const auto path = llum::fuzz::writeInput(data + 1, size - 1, std::string("model.") + ext);
    try {
        llum::ImportedModel model = llum::importModel(path);
        const llum::Weighting w = static_cast<llum::Weighting>(data[0] / 8 % 3);
        llum::Mesh smooth = model.mesh;
        llum::computeVertexNormals(smooth, w);
        checkNormals(smooth);
        checkNormals(llum::expandFlat(model.mesh));
    } catch (const llum::Error&) {
    }
    return 0;
}

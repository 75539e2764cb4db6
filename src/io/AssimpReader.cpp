#include "ReaderSupport.h"
#include "Readers.h"
#include "llum/core/Error.h"

#include <glm/vec3.hpp>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

namespace llum::io {

namespace {

/// Sets `out` to the material of an Assimp mesh; false (and the default) for a stand-in.
bool toMaterial(const aiMaterial* in, Material& out) {
    out = Material::defaults();
    if (!in)
        return false;
    // Loaders of formats without materials make one up: STL names it AI_DEFAULT_MATERIAL_NAME,
    // PLY and OFF leave it unnamed (white or grey). Neither comes from the file; nor does
    // glTF's unnamed default material.
    aiString name;
    if (in->Get(AI_MATKEY_NAME, name) != AI_SUCCESS || name.length == 0 ||
        std::strcmp(name.C_Str(), AI_DEFAULT_MATERIAL_NAME) == 0)
        return false;
    // A key the file does not set keeps its documented default.
    aiColor3D c;
    if (in->Get(AI_MATKEY_COLOR_AMBIENT, c) == AI_SUCCESS)
        out.ambient = {c.r, c.g, c.b};
    if (in->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
        out.diffuse = {c.r, c.g, c.b};
    if (in->Get(AI_MATKEY_COLOR_SPECULAR, c) == AI_SUCCESS)
        out.specular = {c.r, c.g, c.b};
    float shininess = 0.0f;
    if (in->Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && shininess >= 0.0f)
        out.shininess = shininess;
    return true;
}

// Loaders of unindexed formats (STL, PLY's and OFF's faces in Assimp) give each corner its
// own vertex. One vertex per distinct (position, normal, colour), compared bit for bit:
// Assimp's JoinIdenticalVertices merges vertices closer than 1e-5 and so moves a position or
// a normal (PlyRoundTripFuzz: a PLY llum wrote came back with a vertex 1e-7 away moved onto
// its neighbour), and -0 and +0 are kept apart too, so what llum wrote reads back exactly.
// `remap` maps each Assimp vertex to its llum vertex.
std::vector<std::uint32_t> joinExactly(const aiMesh& in) {
    std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> first;
    first.reserve(in.mNumVertices);
    std::vector<std::uint32_t> remap(in.mNumVertices);
    for (unsigned v = 0; v < in.mNumVertices; ++v) {
        VertexKey k{};
        k[0] = bitsOf(in.mVertices[v].x);
        k[1] = bitsOf(in.mVertices[v].y);
        k[2] = bitsOf(in.mVertices[v].z);
        if (in.HasNormals()) {
            k[3] = bitsOf(in.mNormals[v].x);
            k[4] = bitsOf(in.mNormals[v].y);
            k[5] = bitsOf(in.mNormals[v].z);
        }
        if (in.HasVertexColors(0)) {
            k[6] = bitsOf(in.mColors[0][v].r);
            k[7] = bitsOf(in.mColors[0][v].g);
            k[8] = bitsOf(in.mColors[0][v].b);
        }
        remap[v] = first.emplace(k, static_cast<std::uint32_t>(first.size())).first->second;
    }
    return remap;
}

} // namespace

ImportedModel readWithAssimpInProcess(const std::filesystem::path& path) {
    const std::string name = path.string();
    Assimp::Importer importer;
    // SortByPType splits meshes by primitive type; this drops the points and lines.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // Never aiProcess_GenNormals / GenSmoothNormals: llum computes normals as the scene asks.
    const aiScene* scene = importer.ReadFile(
        name, aiProcess_Triangulate | aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene)
        throw ParseError(name + ": cannot import: " + oneLine(importer.GetErrorString()));

    ImportedModel model;
    bool everyMeshHasNormals = true;
    struct {
        bool texcoords = false, textures = false, colourSets = false, tangents = false;
    } noted;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* in = scene->mMeshes[m];
        if (!in || !(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || in->mNumFaces == 0)
            continue;
        const std::vector<std::uint32_t> remap = joinExactly(*in);
        const std::uint32_t kept =
            remap.empty() ? 0 : *std::max_element(remap.begin(), remap.end()) + 1;
        std::vector<unsigned> source(kept); // the first Assimp vertex of each llum vertex
        for (unsigned v = in->mNumVertices; v-- > 0;)
            source[remap[v]] = v;
        Mesh part;
        part.positions.reserve(kept);
        for (unsigned v : source)
            part.positions.emplace_back(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
        if (in->HasNormals()) {
            part.normals.reserve(kept);
            for (unsigned v : source)
                part.normals.emplace_back(in->mNormals[v].x, in->mNormals[v].y, in->mNormals[v].z);
        } else {
            everyMeshHasNormals = false;
        }
        part.indices.reserve(std::size_t(in->mNumFaces) * 3);
        for (unsigned f = 0; f < in->mNumFaces; ++f) {
            const aiFace& face = in->mFaces[f];
            if (face.mNumIndices != 3)
                continue;
            part.indices.insert(
                part.indices.end(),
                {remap[face.mIndices[0]], remap[face.mIndices[1]], remap[face.mIndices[2]]});
        }
        Material material;
        const aiMaterial* aiMat = in->mMaterialIndex < scene->mNumMaterials
                                      ? scene->mMaterials[in->mMaterialIndex]
                                      : nullptr;
        model.hasFileMaterials = toMaterial(aiMat, material) || model.hasFileMaterials;
        part.setMaterial(material);
        // Vertex colours (PLY red green blue, glTF COLOR_0, ...): the per-vertex kd, ka in the
        // default ratio (SPEC §3); alpha is not used.
        if (in->HasVertexColors(0)) {
            model.hasVertexColors = true;
            for (std::uint32_t v = 0; v < kept; ++v) {
                const aiColor4D& c = in->mColors[0][source[v]];
                const glm::vec3 kd(c.r, c.g, c.b);
                if (!std::isfinite(kd.x) || !std::isfinite(kd.y) || !std::isfinite(kd.z))
                    throw ParseError(name + ": vertex " + std::to_string(source[v]) +
                                     ": the colour is not finite");
                part.diffuse[v] = kd;
                part.ambient[v] = Material::ambientFor(kd);
            }
        }
        for (unsigned k = 1; k < AI_MAX_NUMBER_OF_COLOR_SETS; ++k)
            noted.colourSets = noted.colourSets || in->HasVertexColors(k);
        noted.texcoords = noted.texcoords || in->HasTextureCoords(0);
        noted.tangents = noted.tangents || in->HasTangentsAndBitangents();
        if (aiMat)
            for (aiTextureType t :
                 {aiTextureType_DIFFUSE, aiTextureType_SPECULAR, aiTextureType_AMBIENT,
                  aiTextureType_NORMALS, aiTextureType_HEIGHT, aiTextureType_BASE_COLOR})
                noted.textures = noted.textures || aiMat->GetTextureCount(t) > 0;
        model.mesh.append(part);
    }
    // Normals from some meshes only would leave holes: keep them only when all have them.
    if (noted.textures)
        model.notes.push_back(name + ": its textures are not used (llum draws materials and "
                                     "vertex colours only)");
    else if (noted.texcoords)
        model.notes.push_back(name + ": its texture coordinates are not used");
    if (noted.colourSets)
        model.notes.push_back(name + ": only its first set of vertex colours is used");
    if (noted.tangents)
        model.notes.push_back(name + ": its tangents are not used");
    model.hasFileNormals = everyMeshHasNormals && !model.mesh.positions.empty();
    if (!model.hasFileNormals)
        model.mesh.normals.clear();
    return model;
}

} // namespace llum::io

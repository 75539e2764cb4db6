#include "Readers.h"
#include "llum/Error.h"

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>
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

} // namespace

ImportedModel readWithAssimpHere(const std::filesystem::path& path) {
    const std::string name = path.string();
    Assimp::Importer importer;
    // SortByPType splits meshes by primitive type; this drops the points and lines.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_POINT | aiPrimitiveType_LINE);
    // Never aiProcess_GenNormals / GenSmoothNormals: llum computes normals as the scene asks.
    const aiScene* scene =
        importer.ReadFile(name, aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                    aiProcess_SortByPType | aiProcess_JoinIdenticalVertices);
    if (!scene)
        throw ParseError(name + ": cannot import: " + oneLine(importer.GetErrorString()));

    ImportedModel model;
    bool everyMeshHasNormals = true;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* in = scene->mMeshes[m];
        if (!in || !(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || in->mNumFaces == 0)
            continue;
        Mesh part;
        part.positions.reserve(in->mNumVertices);
        for (unsigned v = 0; v < in->mNumVertices; ++v)
            part.positions.emplace_back(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
        if (in->HasNormals()) {
            part.normals.reserve(in->mNumVertices);
            for (unsigned v = 0; v < in->mNumVertices; ++v)
                part.normals.emplace_back(in->mNormals[v].x, in->mNormals[v].y, in->mNormals[v].z);
        } else {
            everyMeshHasNormals = false;
        }
        part.indices.reserve(std::size_t(in->mNumFaces) * 3);
        for (unsigned f = 0; f < in->mNumFaces; ++f) {
            const aiFace& face = in->mFaces[f];
            if (face.mNumIndices != 3)
                continue;
            part.indices.insert(part.indices.end(),
                                {face.mIndices[0], face.mIndices[1], face.mIndices[2]});
        }
        Material material;
        const aiMaterial* aiMat = in->mMaterialIndex < scene->mNumMaterials
                                      ? scene->mMaterials[in->mMaterialIndex]
                                      : nullptr;
        model.hasFileMaterials = toMaterial(aiMat, material) || model.hasFileMaterials;
        part.setMaterial(material);
        model.mesh.append(part);
    }
    // Normals from some meshes only would leave holes: keep them only when all have them.
    model.hasFileNormals = everyMeshHasNormals && !model.mesh.positions.empty();
    if (!model.hasFileNormals)
        model.mesh.normals.clear();
    return model;
}

namespace {

// The child's answer through a pipe: a status byte ('M' mesh, 'E' error), then the data.
template <class T> void put(std::string& out, const std::vector<T>& v) {
    const std::uint64_t n = v.size();
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    if (!v.empty())
        out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

template <class T> bool take(const std::string& in, std::size_t& at, std::vector<T>& v) {
    std::uint64_t n = 0;
    if (in.size() - at < sizeof n)
        return false;
    std::memcpy(&n, in.data() + at, sizeof n);
    at += sizeof n;
    if (n > (in.size() - at) / sizeof(T))
        return false;
    v.resize(n);
    if (n > 0)
        std::memcpy(v.data(), in.data() + at, n * sizeof(T));
    at += n * sizeof(T);
    return true;
}

bool writeAll(int fd, const std::string& s) {
    for (std::size_t done = 0; done < s.size();) {
        const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return false;
        done += std::size_t(n);
    }
    return true;
}

} // namespace

// Assimp 5.2 crashes (SIGSEGV in its post-processing) on some malformed files: the fuzzer
// found a binary PLY that does. So Assimp reads in a child process and sends the mesh back:
// a crash there is an error naming the file, not the end of llum.
ImportedModel readWithAssimp(const std::filesystem::path& path) {
    const std::string name = path.string();
    int fds[2];
    if (::pipe(fds) != 0)
        return readWithAssimpHere(path); // no isolation to be had: read here
    const pid_t child = ::fork();
    if (child < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return readWithAssimpHere(path);
    }
    if (child == 0) {
        ::close(fds[0]);
        // Die of a crash as the signal says (no sanitizer or fuzzer handler inherited from
        // the parent), so the parent can tell.
        for (int sig : {SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT})
            std::signal(sig, SIG_DFL);
        std::string out;
        try {
            const ImportedModel m = readWithAssimpHere(path);
            out = "M";
            out += char(m.hasFileNormals);
            out += char(m.hasFileMaterials);
            put(out, m.mesh.positions);
            put(out, m.mesh.normals);
            put(out, m.mesh.ambient);
            put(out, m.mesh.diffuse);
            put(out, m.mesh.specular);
            put(out, m.mesh.shininess);
            put(out, m.mesh.indices);
            put(out, m.mesh.positionIds);
        } catch (const std::exception& e) {
            out = std::string("E") + e.what();
        }
        _exit(writeAll(fds[1], out) ? 0 : 3);
    }
    ::close(fds[1]);
    // A file that sends Assimp into an endless loop must not stop llum: the child gets
    // LLUM_IMPORT_TIMEOUT seconds (default 300).
    const char* limitText = std::getenv("LLUM_IMPORT_TIMEOUT");
    const int limitSeconds = limitText != nullptr ? std::max(1, std::atoi(limitText)) : 300;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(limitSeconds);
    std::string in;
    char buf[1 << 16];
    bool timedOut = false;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        pollfd p{fds[0], POLLIN, 0};
        const int ready = left.count() > 0 ? ::poll(&p, 1, int(left.count())) : 0;
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready == 0) {
            timedOut = true;
            ::kill(child, SIGKILL);
            break;
        }
        const ssize_t n = ::read(fds[0], buf, sizeof buf);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            break;
        in.append(buf, std::size_t(n));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (timedOut)
        throw ParseError(name + ": cannot import: the importer (Assimp) took more than " +
                         std::to_string(limitSeconds) + " s (LLUM_IMPORT_TIMEOUT)");
    if (WIFSIGNALED(status))
        throw ParseError(name + ": cannot import: the importer (Assimp) crashed on this file (" +
                         strsignal(WTERMSIG(status)) + "); the file is malformed");
    if (in.empty() || (in[0] != 'M' && in[0] != 'E'))
        throw ParseError(name + ": cannot import: the importer (Assimp) stopped without an answer");
    if (in[0] == 'E')
        throw ParseError(in.substr(1));
    ImportedModel m;
    std::size_t at = 3;
    if (in.size() < 3)
        throw ParseError(name + ": cannot import: a truncated answer from the importer");
    m.hasFileNormals = in[1] != 0;
    m.hasFileMaterials = in[2] != 0;
    if (!take(in, at, m.mesh.positions) || !take(in, at, m.mesh.normals) ||
        !take(in, at, m.mesh.ambient) || !take(in, at, m.mesh.diffuse) ||
        !take(in, at, m.mesh.specular) || !take(in, at, m.mesh.shininess) ||
        !take(in, at, m.mesh.indices) || !take(in, at, m.mesh.positionIds))
        throw ParseError(name + ": cannot import: a truncated answer from the importer");
    return m;
}

} // namespace llum::io

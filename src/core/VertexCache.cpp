#include "llum/core/VertexCache.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

namespace llum {

namespace {

constexpr int CACHE = 32;

// Forsyth's scores: the last triangle's three vertices a fixed 0.75 (so the next triangle
// does not just reuse them all), older cache entries falling off as a power, and a boost
// for vertices with few triangles left (finish them before they are evicted).
float vertexScore(int cachePosition, int remaining) {
    if (remaining == 0)
        return -1.0f;
    float score = 0.0f;
    if (cachePosition >= 0) {
        if (cachePosition < 3)
            score = 0.75f;
        else
            score = std::pow(1.0f - float(cachePosition - 3) / float(CACHE - 3), 1.5f);
    }
    return score + 2.0f / std::sqrt(float(remaining));
}

} // namespace

void optimizeTriangleOrder(Mesh& mesh) {
    const std::size_t triangles = mesh.triangleCount(), vertices = mesh.vertexCount();
    if (triangles < 2)
        return;
    const std::vector<std::uint32_t>& idx = mesh.indices;
    // Triangles around each vertex, as offsets into one array.
    std::vector<std::uint32_t> start(vertices + 1, 0), remaining(vertices, 0);
    for (std::uint32_t v : idx)
        ++start[v + 1];
    for (std::size_t v = 0; v < vertices; ++v) {
        remaining[v] = start[v + 1];
        start[v + 1] += start[v];
    }
    std::vector<std::uint32_t> around(idx.size()), fill(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < triangles; ++t)
        for (int c = 0; c < 3; ++c)
            around[fill[idx[3 * t + c]]++] = std::uint32_t(t);

    std::vector<float> score(vertices);
    std::vector<int> position(vertices, -1);
    for (std::size_t v = 0; v < vertices; ++v)
        score[v] = vertexScore(-1, int(remaining[v]));
    std::vector<bool> done(triangles, false);
    std::vector<std::uint32_t> cache, out;
    out.reserve(idx.size());
    cache.reserve(CACHE + 3);
    std::size_t scan = 0; // next triangle in file order not yet drawn
    std::int64_t best = -1;
    for (std::size_t emitted = 0; emitted < triangles; ++emitted) {
        if (best < 0) { // nothing in the cache to continue from: the next one in file order
            while (done[scan])
                ++scan;
            best = std::int64_t(scan);
        }
        const std::size_t t = std::size_t(best);
        done[t] = true;
        for (int c = 0; c < 3; ++c) {
            const std::uint32_t v = idx[3 * t + c];
            out.push_back(v);
            // Take the triangle off the vertex's list of triangles still to draw.
            std::uint32_t* first = &around[start[v]];
            std::uint32_t* last = first + remaining[v];
            *std::find(first, last, std::uint32_t(t)) = *(last - 1);
            --remaining[v];
            // To the front of the cache.
            auto it = std::find(cache.begin(), cache.end(), v);
            if (it != cache.end())
                cache.erase(it);
            cache.insert(cache.begin(), v);
        }
        // Rescore the cache (and the vertices just pushed out of it), then their triangles.
        for (std::size_t i = 0; i < cache.size(); ++i) {
            const std::uint32_t v = cache[i];
            position[v] = i < std::size_t(CACHE) ? int(i) : -1;
            score[v] = vertexScore(position[v], int(remaining[v]));
        }
        best = -1;
        float bestScore = -1.0f;
        for (std::size_t i = 0; i < cache.size(); ++i) {
            const std::uint32_t v = cache[i];
            for (std::uint32_t k = 0; k < remaining[v]; ++k) {
                const std::uint32_t u = around[start[v] + k];
                const float s = score[idx[3 * u]] + score[idx[3 * u + 1]] + score[idx[3 * u + 2]];
                if (s > bestScore) {
                    bestScore = s;
                    best = std::int64_t(u);
                }
            }
        }
        if (cache.size() > std::size_t(CACHE))
            cache.resize(CACHE);
    }
    mesh.indices = std::move(out);
}

double averageCacheMissRatio(const Mesh& mesh, int cacheSize) {
    if (mesh.triangleCount() == 0)
        return 0.0;
    std::deque<std::uint32_t> fifo;
    std::size_t misses = 0;
    for (std::uint32_t v : mesh.indices) {
        if (std::find(fifo.begin(), fifo.end(), v) != fifo.end())
            continue;
        ++misses;
        fifo.push_back(v);
        if (fifo.size() > std::size_t(cacheSize))
            fifo.pop_front();
    }
    return double(misses) / double(mesh.triangleCount());
}

} // namespace llum

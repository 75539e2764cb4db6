#include "llum/core/Normals.h"

#include "FloatBits.h"
#include "Hash.h"
#include "llum/core/Error.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>
#include <optional>
#include <thread>
#include <unordered_map>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace llum {

namespace {

// Below these sizes a second thread costs more than it saves.
constexpr std::size_t MIN_TRIANGLES_PER_THREAD = 32 * 1024;
constexpr std::size_t MIN_VERTICES_PER_THREAD = 64 * 1024;
constexpr unsigned MAX_THREADS = 16;

// A triangle whose edges at `a` are closer to parallel than this (the sine of the angle
// between them) is degenerate: its cross product would be mostly rounding error.
constexpr double MIN_SINE = 1e-6;
// A vertex whose weighted sum of unit normals is shorter than this fraction of the total
// weight has faces that cancel out (a sheet folded onto itself): it gets the fallback.
constexpr float MIN_RESULTANT = 1e-6f;

constexpr std::uint32_t NONE = std::numeric_limits<std::uint32_t>::max();

unsigned workers(std::size_t work, std::size_t minPerThread) {
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t byWork = std::max<std::size_t>(1, work / minPerThread);
    return static_cast<unsigned>(std::min<std::size_t>({hw, byWork, MAX_THREADS}));
}

std::size_t chunkBegin(std::size_t n, unsigned threads, unsigned t) {
    return n * t / threads;
}

// Runs fn(t) for t in [0, threads), the last on the calling thread. The kernels passed here
// do not throw (their memory is allocated before).
template <class F> void runParallel(unsigned threads, F&& fn) {
    if (threads <= 1) {
        fn(0u);
        return;
    }
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (unsigned t = 0; t + 1 < threads; ++t)
        pool.emplace_back([&fn, t] { fn(t); });
    fn(threads - 1);
    for (std::thread& th : pool)
        th.join();
}

// Page faults on freshly allocated memory cost as much as the work here (several ms per MiB
// with 4 KiB pages under a hypervisor), and every array is touched only a few times: large
// arrays ask Linux for transparent huge pages. Advice only; elsewhere plain allocations.
constexpr std::size_t HUGE_PAGE = std::size_t{2} << 20;

void adviseHuge([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const auto begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
    const std::uintptr_t last = (begin + bytes) & ~(HUGE_PAGE - 1);
    if (last > first)
        madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#endif
}

// Resizes an output vector whose memory is fresh, huge pages where they fit in it.
template <class T> void resizeLarge(std::vector<T>& v, std::size_t n) {
    if (v.capacity() < n && n * sizeof(T) >= 2 * HUGE_PAGE) {
        std::vector<T>().swap(v);
        v.reserve(n);
        adviseHuge(v.data(), n * sizeof(T));
    }
    v.resize(n);
}

// An uninitialised scratch array of trivial T, aligned to huge pages when large.
template <class T> class Scratch {
  public:
    explicit Scratch(std::size_t n) {
        const std::size_t bytes = std::max<std::size_t>(1, n * sizeof(T));
        if (bytes >= HUGE_PAGE) {
            const std::size_t rounded = (bytes + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
            data_ = static_cast<T*>(std::aligned_alloc(HUGE_PAGE, rounded));
            if (data_ != nullptr)
                adviseHuge(data_, rounded);
        } else {
            data_ = static_cast<T*>(std::malloc(bytes));
        }
        if (data_ == nullptr)
            throw std::bad_alloc();
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    ~Scratch() { std::free(data_); }
    T* data() const { return data_; }
    T& operator[](std::size_t i) const { return data_[i]; }

  private:
    T* data_ = nullptr;
};

// The triangle's cross product (twice its area along its normal) in double, or zero when
// degenerate; `len` gets its length.
glm::dvec3 crossOrZero(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, double& len) {
    const glm::dvec3 e1 = glm::dvec3(b) - glm::dvec3(a);
    const glm::dvec3 e2 = glm::dvec3(c) - glm::dvec3(a);
    const glm::dvec3 n = glm::cross(e1, e2);
    const double len2 = glm::dot(n, n);
    // Written so that NaN fails it too.
    if (!(len2 > MIN_SINE * MIN_SINE * glm::dot(e1, e1) * glm::dot(e2, e2)) ||
        !std::isfinite(len2)) {
        len = 0.0;
        return glm::dvec3(0.0);
    }
    len = std::sqrt(len2);
    return n;
}

// ---- weld by exact position --------------------------------------------------------------

// The bit pattern of a coordinate, with -0 folded onto +0 so that the two weld together.
std::uint32_t keyBits(float f) {
    const std::uint32_t u = floatBits(f);
    return u == 0x80000000u ? 0u : u;
}

struct Entry {
    std::uint32_t x, y, z; // key bits
    std::uint32_t vertex;
};

std::uint64_t hashKey(std::uint32_t x, std::uint32_t y, std::uint32_t z) {
    return detail::mix64((std::uint64_t{y} << 32 | x) ^ (std::uint64_t{z} * 0x9E3779B97F4A7C15ull));
}

// rep[i] = the smallest vertex index with the same position as vertex i. The vertices are
// first scattered into hash buckets small enough that each bucket's table stays in cache,
// then each bucket is resolved on its own: both steps run on all cores.
void firstOccurrences(const glm::vec3* positions, std::size_t n, std::uint32_t* rep) {
    const unsigned threads = workers(n, MIN_VERTICES_PER_THREAD);
    const int bucketBits = std::clamp(static_cast<int>(std::bit_width(n / 4096)), 0, 8);
    const std::size_t buckets = std::size_t{1} << bucketBits;
    auto bucketOf = [bucketBits](std::uint64_t h) {
        return bucketBits == 0 ? std::size_t{0} : static_cast<std::size_t>(h >> (64 - bucketBits));
    };
    auto entryOf = [&positions](std::size_t i) {
        const glm::vec3& p = positions[i];
        return Entry{keyBits(p.x), keyBits(p.y), keyBits(p.z), static_cast<std::uint32_t>(i)};
    };

    // Counting sort by bucket, stable, so each bucket lists its vertices in index order.
    std::vector<std::size_t> offsets(static_cast<std::size_t>(threads) * buckets, 0);
    runParallel(threads, [&](unsigned t) {
        std::size_t* count = offsets.data() + t * buckets;
        for (std::size_t i = chunkBegin(n, threads, t), e = chunkBegin(n, threads, t + 1); i < e;
             ++i) {
            const Entry k = entryOf(i);
            ++count[bucketOf(hashKey(k.x, k.y, k.z))];
        }
    });
    std::vector<std::size_t> bucketStart(buckets + 1, 0);
    std::size_t running = 0;
    for (std::size_t b = 0; b < buckets; ++b) {
        bucketStart[b] = running;
        for (unsigned t = 0; t < threads; ++t) {
            const std::size_t c = offsets[t * buckets + b];
            offsets[t * buckets + b] = running;
            running += c;
        }
    }
    bucketStart[buckets] = running;
    Scratch<Entry> entries(n);
    runParallel(threads, [&](unsigned t) {
        std::size_t* next = offsets.data() + t * buckets;
        for (std::size_t i = chunkBegin(n, threads, t), e = chunkBegin(n, threads, t + 1); i < e;
             ++i) {
            const Entry k = entryOf(i);
            entries[next[bucketOf(hashKey(k.x, k.y, k.z))]++] = k;
        }
    });

    runParallel(threads, [&](unsigned t) {
        std::vector<std::uint32_t> table;
        for (std::size_t b = chunkBegin(buckets, threads, t),
                         e = chunkBegin(buckets, threads, t + 1);
             b < e; ++b) {
            const Entry* first = entries.data() + bucketStart[b];
            const std::size_t size = bucketStart[b + 1] - bucketStart[b];
            if (size == 0)
                continue;
            const std::size_t mask = std::bit_ceil(2 * size) - 1;
            table.assign(mask + 1, NONE);
            for (std::size_t k = 0; k < size; ++k) {
                const Entry& en = first[k];
                std::size_t slot = static_cast<std::size_t>(hashKey(en.x, en.y, en.z)) & mask;
                for (;; slot = (slot + 1) & mask) {
                    if (table[slot] == NONE) {
                        table[slot] = static_cast<std::uint32_t>(k);
                        rep[en.vertex] = en.vertex;
                        break;
                    }
                    const Entry& other = first[table[slot]];
                    if (other.x == en.x && other.y == en.y && other.z == en.z) {
                        rep[en.vertex] = other.vertex;
                        break;
                    }
                }
            }
        }
    });
}

// Dense ids in order of first appearance from rep (rep[i] <= i, rep[rep[i]] == rep[i]);
// returns their count.
std::uint32_t denseIds(const std::uint32_t* rep, std::size_t n, std::uint32_t* ids) {
    const unsigned threads = workers(n, MIN_VERTICES_PER_THREAD);
    std::vector<std::uint32_t> firsts(threads + 1, 0);
    runParallel(threads, [&](unsigned t) {
        std::uint32_t c = 0;
        for (std::size_t i = chunkBegin(n, threads, t), e = chunkBegin(n, threads, t + 1); i < e;
             ++i)
            c += rep[i] == i;
        firsts[t + 1] = c;
    });
    for (unsigned t = 0; t < threads; ++t)
        firsts[t + 1] += firsts[t];
    // Two passes: a later vertex's first occurrence may lie in another thread's chunk.
    runParallel(threads, [&](unsigned t) {
        std::uint32_t next = firsts[t];
        for (std::size_t i = chunkBegin(n, threads, t), e = chunkBegin(n, threads, t + 1); i < e;
             ++i)
            if (rep[i] == i)
                ids[i] = next++;
    });
    runParallel(threads, [&](unsigned t) {
        for (std::size_t i = chunkBegin(n, threads, t), e = chunkBegin(n, threads, t + 1); i < e;
             ++i)
            if (rep[i] != i)
                ids[i] = ids[rep[i]];
    });
    return firsts[threads];
}

// Dense ids from the mesh's own position ids, renumbered in order of first appearance;
// returns their count.
std::uint32_t renumber(const std::uint32_t* source, std::size_t n, std::uint32_t* ids) {
    std::uint32_t next = 0;
    const std::uint32_t maxId = n == 0 ? 0 : *std::max_element(source, source + n);
    if (maxId <= 4 * n + 1024) {
        std::vector<std::uint32_t> remap(std::size_t{maxId} + 1, NONE);
        for (std::size_t i = 0; i < n; ++i) {
            std::uint32_t& r = remap[source[i]];
            if (r == NONE)
                r = next++;
            ids[i] = r;
        }
    } else { // sparse ids: not worth a table as large as the largest id
        std::unordered_map<std::uint32_t, std::uint32_t> remap;
        for (std::size_t i = 0; i < n; ++i) {
            auto [it, inserted] = remap.try_emplace(source[i], next);
            next += inserted;
            ids[i] = it->second;
        }
    }
    return next;
}

// The mesh's position ids as smoothing groups, when they are compact enough to index an
// array: `group` points at positionIds, or at `merged` where the source listed one position
// under several ids (the Utah teapot's patch seams: 792 `v` lines, 529 positions), which are
// then merged by exact position. Only the ids' positions are welded, one per id, fewer than
// the vertices when a position has several normals or materials. False when the ids are
// sparse. `groups` gets one more than the largest group.
bool idGroups(const Mesh& mesh, std::optional<Scratch<std::uint32_t>>& merged,
              const std::uint32_t*& group, std::uint32_t& groups) {
    const std::size_t n = mesh.positions.size();
    if (mesh.positionIds.empty() || n == 0)
        return false;
    const std::uint32_t* ids = mesh.positionIds.data();
    const std::uint32_t maxId = *std::max_element(ids, ids + n);
    if (maxId > 4 * n + 1024)
        return false;
    const std::size_t count = std::size_t{maxId} + 1;
    // An id no vertex uses keeps NaN (validate() refuses NaN positions): never merged.
    Scratch<glm::vec3> idPosition(count);
    std::fill(idPosition.data(), idPosition.data() + count,
              glm::vec3(std::numeric_limits<float>::quiet_NaN()));
    for (std::size_t v = 0; v < n; ++v)
        idPosition[ids[v]] = mesh.positions[v];
    Scratch<std::uint32_t> rep(count);
    firstOccurrences(idPosition.data(), count, rep.data());
    bool duplicates = false;
    for (std::size_t i = 0; i < count && !duplicates; ++i)
        duplicates = rep[i] != i && !std::isnan(idPosition[i].x);
    groups = static_cast<std::uint32_t>(count);
    if (!duplicates) {
        group = ids;
        return true;
    }
    merged.emplace(n);
    std::uint32_t* out = merged->data();
    const unsigned threads = workers(n, MIN_VERTICES_PER_THREAD);
    runParallel(threads, [&](unsigned t) {
        for (std::size_t v = chunkBegin(n, threads, t), e = chunkBegin(n, threads, t + 1); v < e;
             ++v)
            out[v] = rep[ids[v]];
    });
    group = out;
    return true;
}

// weldIds into `ids` (positions.size() entries); returns the count.
std::uint32_t weldInto(const Mesh& mesh, std::uint32_t* ids) {
    const std::size_t n = mesh.positions.size();
    std::optional<Scratch<std::uint32_t>> merged;
    const std::uint32_t* group = nullptr;
    std::uint32_t groups = 0;
    if (idGroups(mesh, merged, group, groups))
        return renumber(group, n, ids);
    Scratch<std::uint32_t> rep(n);
    firstOccurrences(mesh.positions.data(), n, rep.data());
    return denseIds(rep.data(), n, ids);
}

void checkIds(const Mesh& mesh) {
    if (!mesh.positionIds.empty() && mesh.positionIds.size() != mesh.positions.size())
        throw ParseError("mesh: " + std::to_string(mesh.positionIds.size()) + " position ids for " +
                         std::to_string(mesh.positions.size()) + " vertices");
}

// ---- vertex normals ----------------------------------------------------------------------

// atan2(y, x) for y >= 0, within 2e-7 of the true angle: Abramowitz & Stegun 4.4.49 (error
// 2e-8 on [0, 1]) after folding the argument into [0, 1]. glibc's atan2 costs more than the
// rest of the angle-weighted pass together.
float angleOf(float y, float x) {
    const float ax = std::abs(x);
    const float lo = std::min(ax, y), hi = std::max(ax, y);
    if (!(hi > 0.0f))
        return 0.0f;
    const float t = lo / hi;
    const float s = t * t;
    float r = 0.0028662257f;
    for (float c : {-0.0161657367f, 0.0429096138f, -0.0752896400f, 0.1065626393f, -0.1420889944f,
                    0.1999355085f, -0.3333314528f, 1.0f})
        r = r * s + c;
    r *= t;
    if (y > ax)
        r = std::numbers::pi_v<float> / 2 - r;
    if (x < 0.0f)
        r = std::numbers::pi_v<float> - r;
    return r;
}

struct Sum {
    float x = 0.0f, y = 0.0f, z = 0.0f;
    float weight = 0.0f; // sum of the weights, to tell a cancelled sum from a small one
};

// Adds every usable triangle's weighted unit normal to the sums of its corners whose group
// lies in [lo, hi). Triangles are visited in order whatever the range, so the result is the
// same bit for bit however the groups are split between threads.
void accumulate(const Mesh& mesh, const std::uint32_t* group, Weighting weighting, std::uint32_t lo,
                std::uint32_t hi, Sum* sums) {
    const std::uint32_t span = hi - lo;
    const std::uint32_t* idx = mesh.indices.data();
    const glm::vec3* pos = mesh.positions.data();
    const std::size_t triangles = mesh.triangleCount();
    for (std::size_t f = 0; f < triangles; ++f) {
        const std::uint32_t i[3] = {idx[3 * f], idx[3 * f + 1], idx[3 * f + 2]};
        // Unsigned wrap-around: g - lo < span exactly when lo <= g < hi.
        const std::uint32_t g[3] = {group[i[0]] - lo, group[i[1]] - lo, group[i[2]] - lo};
        const bool mine[3] = {g[0] < span, g[1] < span, g[2] < span};
        if (!(mine[0] || mine[1] || mine[2]))
            continue;
        const glm::vec3 &a = pos[i[0]], &b = pos[i[1]], &c = pos[i[2]];
        double len;
        const glm::dvec3 n = crossOrZero(a, b, c, len);
        if (len == 0.0)
            continue;
        const glm::dvec3 unit = n / len;
        double w[3] = {1.0, 1.0, 1.0};
        switch (weighting) {
        case Weighting::Uniform:
            break;
        case Weighting::Area:
            w[0] = w[1] = w[2] = 0.5 * len;
            break;
        case Weighting::Angle: {
            // atan2(|e1 x e2|, e1 . e2) is accurate for every angle; |e1 x e2| is 2 x area
            // at each corner, and the three angles sum to pi.
            const glm::dvec3 da(a), db(b), dc(c);
            const auto l = static_cast<float>(len);
            w[0] = angleOf(l, static_cast<float>(glm::dot(db - da, dc - da)));
            w[1] = angleOf(l, static_cast<float>(glm::dot(dc - db, da - db)));
            w[2] = std::max(0.0, std::numbers::pi - w[0] - w[1]);
            break;
        }
        }
        for (int k = 0; k < 3; ++k) {
            if (!mine[k])
                continue;
            Sum& s = sums[lo + g[k]];
            s.x += static_cast<float>(unit.x * w[k]);
            s.y += static_cast<float>(unit.y * w[k]);
            s.z += static_cast<float>(unit.z * w[k]);
            s.weight += static_cast<float>(w[k]);
        }
    }
}

glm::vec3 resultant(const Sum& s) {
    const float len = std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
    if (!(len > MIN_RESULTANT * s.weight) || !std::isfinite(len))
        return FALLBACK_NORMAL;
    return {s.x / len, s.y / len, s.z / len};
}

} // namespace

glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    double len;
    const glm::dvec3 n = crossOrZero(a, b, c, len);
    return len == 0.0 ? glm::vec3(0.0f) : glm::vec3(n / len);
}

std::vector<glm::vec3> faceNormals(const Mesh& mesh) {
    const std::size_t triangles = mesh.triangleCount();
    std::vector<glm::vec3> normals(triangles);
    const unsigned threads = workers(triangles, MIN_TRIANGLES_PER_THREAD);
    runParallel(threads, [&](unsigned t) {
        for (std::size_t f = chunkBegin(triangles, threads, t),
                         e = chunkBegin(triangles, threads, t + 1);
             f < e; ++f) {
            const std::uint32_t* i = mesh.indices.data() + 3 * f;
            normals[f] =
                faceNormal(mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]);
        }
    });
    return normals;
}

std::vector<std::uint32_t> weldIds(const Mesh& mesh, std::uint32_t& count) {
    checkIds(mesh);
    std::vector<std::uint32_t> ids;
    resizeLarge(ids, mesh.positions.size());
    count = weldInto(mesh, ids.data());
    return ids;
}

void computeVertexNormals(Mesh& mesh, Weighting weighting) {
    checkIds(mesh);
    const std::size_t n = mesh.positions.size();
    assert(std::all_of(mesh.indices.begin(), mesh.indices.end(),
                       [n](std::uint32_t i) { return i < n; }) &&
           "computeVertexNormals(): index out of range; validate() the mesh first");

    // The mesh's own ids (merged where they share a position) are used as they are when they
    // are compact enough to index an array.
    std::optional<Scratch<std::uint32_t>> welded;
    const std::uint32_t* group = nullptr;
    std::uint32_t groups = 0;
    if (!idGroups(mesh, welded, group, groups)) {
        welded.emplace(n);
        groups = weldInto(mesh, welded->data());
        group = welded->data();
    }

    Scratch<Sum> sums(groups);
    const unsigned threads = workers(mesh.triangleCount(), MIN_TRIANGLES_PER_THREAD);
    // Each thread owns a range of groups and adds only to those: no locks, no per-thread
    // copies to merge, and the same result as one thread. In a mesh stored in a coherent
    // order each thread does little besides its own share.
    runParallel(threads, [&](unsigned t) {
        const auto lo = static_cast<std::uint32_t>(chunkBegin(groups, threads, t));
        const auto hi = static_cast<std::uint32_t>(chunkBegin(groups, threads, t + 1));
        std::fill(sums.data() + lo, sums.data() + hi, Sum{});
        accumulate(mesh, group, weighting, lo, hi, sums.data());
    });
    resizeLarge(mesh.normals, n);
    const unsigned vthreads = workers(n, MIN_VERTICES_PER_THREAD);
    runParallel(vthreads, [&](unsigned t) {
        for (std::size_t v = chunkBegin(n, vthreads, t), e = chunkBegin(n, vthreads, t + 1); v < e;
             ++v)
            mesh.normals[v] = resultant(sums[group[v]]);
    });
}

Mesh expandFlat(const Mesh& mesh) {
    const std::size_t triangles = mesh.triangleCount();
    const std::size_t n = mesh.positions.size();
    Mesh flat;
    flat.positions.resize(3 * triangles);
    flat.normals.resize(3 * triangles);
    flat.indices.resize(3 * triangles);
    const bool material = mesh.ambient.size() == n && mesh.diffuse.size() == n &&
                          mesh.specular.size() == n && mesh.shininess.size() == n && n > 0;
    if (material) {
        flat.ambient.resize(3 * triangles);
        flat.diffuse.resize(3 * triangles);
        flat.specular.resize(3 * triangles);
        flat.shininess.resize(3 * triangles);
    }
    const bool ids = mesh.positionIds.size() == n && n > 0;
    if (ids)
        flat.positionIds.resize(3 * triangles);
    for (std::size_t f = 0; f < triangles; ++f) {
        const std::uint32_t* i = mesh.indices.data() + 3 * f;
        glm::vec3 normal =
            faceNormal(mesh.positions[i[0]], mesh.positions[i[1]], mesh.positions[i[2]]);
        if (normal == glm::vec3(0.0f))
            normal = FALLBACK_NORMAL;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::size_t out = 3 * f + k;
            const std::uint32_t in = i[k];
            flat.positions[out] = mesh.positions[in];
            flat.normals[out] = normal;
            flat.indices[out] = static_cast<std::uint32_t>(out);
            if (material) {
                flat.ambient[out] = mesh.ambient[in];
                flat.diffuse[out] = mesh.diffuse[in];
                flat.specular[out] = mesh.specular[in];
                flat.shininess[out] = mesh.shininess[in];
            }
            if (ids)
                flat.positionIds[out] = mesh.positionIds[in];
        }
    }
    return flat;
}

} // namespace llum

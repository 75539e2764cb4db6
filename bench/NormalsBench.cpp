// Weld and smoothed vertex normals on a ~3.5M-triangle mesh (the target: under 0.15 s on two
// cores for the normals). Real time, since the work runs on several threads.
#include "llum/core/Normals.h"
#include "llum/core/Primitives.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace {

constexpr int GRID = 1323; // 2 x 1323^2 = 3,500,658 triangles, 1324^2 vertices

// A wavy grid, so that the normals are not all alike.
const llum::Mesh& grid() {
    static const llum::Mesh mesh = [] {
        llum::Mesh m = llum::makeQuad(GRID);
        for (glm::vec3& p : m.positions)
            p.z = 0.1f * std::sin(7.0f * p.x) * std::cos(5.0f * p.y);
        return m;
    }();
    return mesh;
}

const llum::Mesh& gridWithIds() {
    static const llum::Mesh mesh = [] {
        llum::Mesh m = grid();
        m.positionIds.resize(m.vertexCount());
        std::iota(m.positionIds.begin(), m.positionIds.end(), 0u);
        return m;
    }();
    return mesh;
}

// The same surface as a triangle soup (three vertices per triangle, as an STL file gives):
// 10.5M vertices for the weld to join.
const llum::Mesh& soup() {
    static const llum::Mesh mesh = [] {
        const llum::Mesh& g = grid();
        llum::Mesh m;
        m.positions.reserve(g.indices.size());
        for (std::uint32_t i : g.indices)
            m.positions.push_back(g.positions[i]);
        m.indices.resize(g.indices.size());
        std::iota(m.indices.begin(), m.indices.end(), 0u);
        return m;
    }();
    return mesh;
}

// The grid's triangles in random order: the worst case for the threads' division of labour
// (each thread owns a range of vertices and skips the triangles that do not touch it).
const llum::Mesh& shuffled() {
    static const llum::Mesh mesh = [] {
        llum::Mesh m = grid();
        std::vector<std::uint32_t> order(m.triangleCount());
        std::iota(order.begin(), order.end(), 0u);
        std::shuffle(order.begin(), order.end(), std::mt19937(12345));
        std::vector<std::uint32_t> indices(m.indices.size());
        for (std::size_t f = 0; f < order.size(); ++f)
            for (int k = 0; k < 3; ++k)
                indices[3 * f + k] = m.indices[3 * order[f] + k];
        m.indices = std::move(indices);
        return m;
    }();
    return mesh;
}

void weld(benchmark::State& state, const llum::Mesh& mesh) {
    std::uint32_t count = 0;
    for (auto _ : state) {
        auto ids = llum::weldIds(mesh, count);
        benchmark::DoNotOptimize(ids.data());
    }
    state.counters["vertices"] = static_cast<double>(mesh.vertexCount());
    state.counters["welded"] = count;
}

void normals(benchmark::State& state, const llum::Mesh& source, llum::Weighting weighting) {
    llum::Mesh mesh = source;
    for (auto _ : state) {
        llum::computeVertexNormals(mesh, weighting);
        benchmark::DoNotOptimize(mesh.normals.data());
    }
    state.counters["triangles"] = static_cast<double>(mesh.triangleCount());
}

// As a freshly loaded mesh sees it: the output array is allocated (and faulted in) each time.
void BM_NormalsUniformFreshOutput(benchmark::State& state) {
    llum::Mesh mesh = grid();
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<glm::vec3>().swap(mesh.normals);
        state.ResumeTiming();
        llum::computeVertexNormals(mesh, llum::Weighting::Uniform);
        benchmark::DoNotOptimize(mesh.normals.data());
    }
}

void BM_WeldByPosition(benchmark::State& s) {
    weld(s, grid());
}
void BM_WeldByPositionIds(benchmark::State& s) {
    weld(s, gridWithIds());
}
void BM_WeldSoupByPosition(benchmark::State& s) {
    weld(s, soup());
}
void BM_NormalsUniformByPosition(benchmark::State& s) {
    normals(s, grid(), llum::Weighting::Uniform);
}
void BM_NormalsUniformByPositionIds(benchmark::State& s) {
    normals(s, gridWithIds(), llum::Weighting::Uniform);
}
void BM_NormalsAreaByPosition(benchmark::State& s) {
    normals(s, grid(), llum::Weighting::Area);
}
void BM_NormalsAngleByPosition(benchmark::State& s) {
    normals(s, grid(), llum::Weighting::Angle);
}
void BM_NormalsUniformSoup(benchmark::State& s) {
    normals(s, soup(), llum::Weighting::Uniform);
}
void BM_NormalsUniformShuffled(benchmark::State& s) {
    normals(s, shuffled(), llum::Weighting::Uniform);
}

} // namespace

BENCHMARK(BM_WeldByPosition)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WeldByPositionIds)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WeldSoupByPosition)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NormalsUniformByPosition)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NormalsUniformByPositionIds)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NormalsAreaByPosition)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NormalsAngleByPosition)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NormalsUniformSoup)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NormalsUniformFreshOutput)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NormalsUniformShuffled)->Unit(benchmark::kMillisecond)->UseRealTime();

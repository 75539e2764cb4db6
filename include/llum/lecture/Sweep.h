#pragma once

#include "llum/lecture/Plot.h"
#include "llum/lecture/RatioInterval.h"

#include "llum/core/Scene.h"
#include "llum/gl/GlRenderer.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace llum::lecture {

/// The cost sweep: a square grid filling a square viewport (orthographic, every pixel
/// covered once), lit by 1 or 8 point lights, per vertex (gouraud) or per fragment (phong).
/// Each cell (resolution, mesh, lights) draws its gouraud and phong frames in turns, each
/// finished with glFinish, the order swapped every round, until the interval of the
/// phong/gouraud ratio (RatioInterval.h) is narrow, `maxPairs` rounds were drawn, or the
/// cell's time budget is spent (never fewer than `minPairs` rounds).
struct SweepConfig {
    std::vector<int> resolutions{256, 512, 1024, 2048};    ///< square image sides
    std::vector<int> gridSides{1, 10, 32, 100, 316, 1000}; ///< 2 n^2 triangles: 2 .. 2M
    std::vector<int> lightCounts{1, 8};
    int minPairs = 6; ///< the fewest rounds with a 95% interval of the median
    int maxPairs = 400;
    double budgetMs = 4000.0;  ///< per cell, after its first minPairs rounds if need be
    double narrowWidth = 0.06; ///< stop once high / low <= 1 + narrowWidth

    /// A short sweep for tests and `llum experiment cost`: 32^2 and 128^2, 2 to 200k
    /// triangles (tiny images reach a triangle per pixel with few triangles), 3 s a cell at
    /// most.
    static SweepConfig quick();
};

struct SweepRow {
    int resolution = 0;
    std::size_t triangles = 0, vertices = 0;
    Shading shading = Shading::Gouraud;
    int lights = 1;
    double frameMs = 0.0;              ///< median, each frame finished with glFinish
    RatioInterval ratio;               ///< phong / gouraud of its cell (both rows hold it)
    ShaderInvocations queried;         ///< from the driver's counters, one frame
    std::uint64_t computedVertex = 0;  ///< vertices of the mesh (each shaded once at best)
    std::uint64_t computedIndices = 0; ///< indices drawn (each shaded once with no reuse)
    std::uint64_t coveredPixels = 0;   ///< pixels the mesh covers, counted in a render
    /// Phong rows: the median of the same frame lit once per covered pixel
    /// (GlRenderer::setDeferredLighting), timed in the same rounds beside the lecture's
    /// forward pipeline, which frameMs and ratio are; none where the driver cannot.
    std::optional<double> deferredMs;
};

/// One mesh of a crossover: what its interval supports.
struct MeshVerdict {
    std::size_t triangles = 0;
    RatioInterval ratio;
    CostVerdict verdict = CostVerdict::NotDistinguishable;
};

/// Where per-fragment lighting stops being dearer, per resolution and light count: the
/// smallest mesh from which no phong frame is shown dearer than its gouraud frame, that mesh
/// and every larger one (0: phong dearer at the largest). Verdicts from the intervals only.
struct Crossover {
    int resolution = 0, lights = 0;
    std::size_t triangles = 0;
    double trianglesPerPixel = 0.0;
    std::vector<MeshVerdict> meshes; ///< smallest first
    /// The same by work, not time: the smallest mesh where phong's lighting evaluations (FS
    /// invocations) are no more than gouraud's (VS invocations); driver counts where there
    /// are, computed otherwise (covered pixels, mesh vertices). 0: not reached.
    std::size_t countTriangles = 0;
    std::size_t largestMesh = 0; ///< triangles of the largest mesh measured
    RatioInterval atLargest;     ///< phong / gouraud frame time there
};

std::vector<SweepRow> runSweep(const SweepConfig& config, GlRenderer& renderer,
                               const std::function<void(const SweepRow&)>& progress = {});
std::vector<Crossover> crossovers(const std::vector<SweepRow>& rows);
std::string sweepCsv(const std::vector<SweepRow>& rows);
/// phong / gouraud frame-time ratio against triangles, one series per resolution (1 light
/// and 8 lights).
Plot sweepPlot(const std::vector<SweepRow>& rows);
/// The crossover in words, from the verdicts alone (the same sentence whenever they are):
/// "phong dearer at every mesh size measured", "phong not shown dearer from 199712 triangles
/// (12.19 triangles per pixel)" (not shown dearer: cheaper or not distinguishable there and at
/// every larger mesh), "phong not shown dearer at any mesh size measured", or "phong dearer at
/// the largest mesh measured (N triangles)".
std::string verdictSentence(const Crossover& c);
/// Per crossover: its verdict sentence, the intervals it rests on, and the count by work.
std::string describeCrossovers(const std::vector<Crossover>& c);

} // namespace llum::lecture

#pragma once

#include "llum/lecture/Plot.h"

#include "llum/GlRenderer.h"
#include "llum/Scene.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace llum::lecture {

/// The cost sweep: a square grid filling a square viewport (orthographic, every pixel
/// covered once), lit by 1 or 8 point lights, per vertex (gouraud) or per fragment (phong).
struct SweepConfig {
    std::vector<int> resolutions{256, 512, 1024, 2048};    ///< square image sides
    std::vector<int> gridSides{1, 10, 32, 100, 316, 1000}; ///< 2 n^2 triangles: 2 .. 2M
    std::vector<int> lightCounts{1, 8};
    int frames = 7;

    /// A short sweep for tests and `llum experiment cost`: 32^2 and 128^2, 2 to 200k
    /// triangles, 3 frames (tiny images reach a triangle per pixel with few triangles).
    static SweepConfig quick();
};

struct SweepRow {
    int resolution = 0;
    std::size_t triangles = 0, vertices = 0;
    Shading shading = Shading::Gouraud;
    int lights = 1;
    double frameMs = 0.0;              ///< median, each frame finished with glFinish
    ShaderInvocations queried;         ///< from the driver's counters, one frame
    std::uint64_t computedVertex = 0;  ///< vertices of the mesh (each shaded once at best)
    std::uint64_t computedIndices = 0; ///< indices drawn (each shaded once with no reuse)
    std::uint64_t coveredPixels = 0;   ///< pixels the mesh covers, counted in a render
};

/// Where per-fragment lighting stops being dearer, per resolution and light count: the
/// smallest mesh whose phong frame is no slower than its gouraud frame (0: not reached).
struct Crossover {
    int resolution = 0, lights = 0;
    std::size_t triangles = 0;
    double trianglesPerPixel = 0.0;
    /// The same by work, not time: the smallest mesh where phong's lighting evaluations (FS
    /// invocations) are no more than gouraud's (VS invocations); driver counts where there
    /// are, computed otherwise (covered pixels, mesh vertices). 0: not reached.
    std::size_t countTriangles = 0;
    std::size_t largestMesh = 0; ///< triangles of the largest mesh measured
    double ratioAtLargest = 0.0; ///< phong / gouraud frame time there
};

std::vector<SweepRow> runSweep(const SweepConfig& config, GlRenderer& renderer,
                               const std::function<void(const SweepRow&)>& progress = {});
std::vector<Crossover> crossovers(const std::vector<SweepRow>& rows);
std::string sweepCsv(const std::vector<SweepRow>& rows);
/// phong / gouraud frame-time ratio against triangles, one series per resolution (1 light
/// and 8 lights).
Plot sweepPlot(const std::vector<SweepRow>& rows);
/// One line per crossover, in words.
std::string describeCrossovers(const std::vector<Crossover>& c);

} // namespace llum::lecture

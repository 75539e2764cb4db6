#include "llum/soft/SoftRenderer.h"

#include "Pipeline.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <thread>

namespace llum {

namespace {

// Rows per band: a band is rasterised and shaded by one thread, with its own depth and
// visibility buffer rows, so threads never share a pixel.
constexpr int BAND_ROWS = 16;

struct Chunk {
    std::vector<soft::SetupTriangle> triangles;
    std::vector<std::vector<std::uint32_t>> bands; ///< per band: indices into triangles, in order
};

int threadCount(const RenderOptions& o) {
    if (o.threads > 0)
        return o.threads;
    return std::max(1, int(std::thread::hardware_concurrency()));
}

template <class F> void runThreads(int n, F&& fn) {
    std::vector<std::thread> pool;
    for (int i = 1; i < n; ++i)
        pool.emplace_back([&fn, i] { fn(i); });
    fn(0);
    for (std::thread& t : pool)
        t.join();
}

} // namespace

Image SoftRenderer::render(const Scene& scene, const RenderOptions& options) const {
    // Flat shading with face normals (the default): each triangle its own corners, carrying
    // its face normal, as the GPU renderer draws it.
    if (litWithFaceNormals(scene))
        return renderDrawn(facetedForDrawing(scene), options);
    return renderDrawn(scene, options);
}

Image SoftRenderer::renderDrawn(const Scene& scene, const RenderOptions& options) const {
    const int W = scene.image.width, H = scene.image.height;
    const int threads = threadCount(options);
    const soft::Frame frame = soft::vertexStage(scene, threads);
    const int bandCount = (H + BAND_ROWS - 1) / BAND_ROWS;

    // Primitive assembly, clipping and setup, in parallel over contiguous runs of triangles;
    // each run keeps submission order, and runs are visited in order, so the depth test
    // sees the triangles in the order the GPU does.
    std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> runs;
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const std::size_t n = scene.objects[o].mesh.triangleCount();
        const std::size_t parts = std::min<std::size_t>(std::size_t(threads) * 2, n / 2048 + 1);
        for (std::size_t p = 0; p < parts; ++p)
            runs.push_back({o, {n * p / parts, n * (p + 1) / parts}});
    }
    std::vector<Chunk> chunks(runs.size());
    std::atomic<std::size_t> nextRun{0};
    runThreads(std::min<int>(threads, int(runs.size())), [&](int) {
        for (std::size_t r; (r = nextRun++) < runs.size();) {
            Chunk& c = chunks[r];
            soft::assemble(scene, frame, runs[r].first, runs[r].second.first, runs[r].second.second,
                           c.triangles);
            c.bands.assign(std::size_t(bandCount), {});
            for (std::size_t i = 0; i < c.triangles.size(); ++i) {
                const soft::SetupTriangle& t = c.triangles[i];
                for (int b = t.minY / BAND_ROWS; b <= t.maxY / BAND_ROWS; ++b)
                    c.bands[std::size_t(b)].push_back(std::uint32_t(i));
            }
        }
    });

    Image image(W, H);
    const glm::vec3 bg = scene.image.background;
    const glm::u8vec4 background(soft::toUnorm8(bg.r), soft::toUnorm8(bg.g), soft::toUnorm8(bg.b),
                                 255);
    std::atomic<int> nextBand{0};
    runThreads(std::min(threads, bandCount), [&](int) {
        std::vector<std::uint32_t> depth(std::size_t(W) * BAND_ROWS);
        std::vector<const soft::SetupTriangle*> visible(std::size_t(W) * BAND_ROWS);
        for (int b; (b = nextBand++) < bandCount;) {
            const int y0 = b * BAND_ROWS, y1 = std::min(H, y0 + BAND_ROWS);
            std::fill(depth.begin(), depth.end(), soft::DEPTH_MAX); // glClearDepth(1)
            std::fill(visible.begin(), visible.end(), nullptr);
            // Depth pass: GL_LESS on the GPU's 24-bit depth buffer. Depths are quantised as
            // the GPU stores them, so two surfaces closer than 2^-24 tie the same way there
            // and here: the one drawn first stays.
            for (const Chunk& c : chunks)
                for (std::uint32_t i : c.bands[std::size_t(b)]) {
                    const soft::SetupTriangle& t = c.triangles[i];
                    soft::rasterise(t, y0, y1, [&](int x, int y, const auto& /*edges*/) {
                        const std::size_t p = std::size_t(y - y0) * W + std::size_t(x);
                        const std::uint32_t z = soft::depthAt(t, x, y);
                        if (z < depth[p]) {
                            depth[p] = z;
                            visible[p] = &t;
                        }
                    });
                }
            // Fragment pass: with no blending, shading only the fragment that won the depth
            // test gives the image that shading every fragment in order gives.
            for (int y = y0; y < y1; ++y)
                for (int x = 0; x < W; ++x) {
                    const soft::SetupTriangle* t = visible[std::size_t(y - y0) * W + x];
                    const int row = H - 1 - y; // GL row 0 is the bottom, the image's the top
                    if (!t) {
                        image.set(x, row, background);
                        continue;
                    }
                    const soft::Weights w = soft::weightsAt(*t, x, y, options.interpolation);
                    const glm::vec3 c = soft::fragmentColor(scene, frame, *t, w.original);
                    image.set(x, row,
                              {soft::toUnorm8(c.r), soft::toUnorm8(c.g), soft::toUnorm8(c.b), 255});
                }
        }
    });
    return image;
}

} // namespace llum

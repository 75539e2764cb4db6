#include "llum/lecture/Experiments.h"

#include "llum/core/Composite.h"
#include "llum/lecture/LectureScenes.h"
#include "llum/lecture/Sweep.h"

#include "llum/core/Error.h"
#include "llum/core/ImageCompare.h"
#include "llum/gl/GlRenderer.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Png.h"

#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace llum::lecture {

namespace fs = std::filesystem;

namespace {

constexpr int SIZE = 256;
constexpr float HEIGHTS[] = {1.0f, 0.5f, 0.25f, 0.1f};
// Interpolation cannot make the centre brighter than the vertices it is interpolated from;
// a few levels of slack for 8-bit rounding and the pixels being near, not at, the vertices.
constexpr int SLACK = 4;

double luminance(glm::u8vec4 c) {
    return (int(c.r) + int(c.g) + int(c.b)) / 3.0;
}

// The pixel where an object-space point of the scene's first object lands.
glm::ivec2 pixelOf(const Scene& s, glm::vec3 p) {
    const glm::vec4 clip = s.camera.proj(float(s.image.width) / float(s.image.height)) *
                           s.camera.view() * s.objects[0].transform * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {int((ndc.x * 0.5f + 0.5f) * s.image.width),
            int((0.5f - ndc.y * 0.5f) * s.image.height)};
}

void ensureFolder(const fs::path& folder) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        throw IoError("cannot create the folder " + folder.string() + ": " + ec.message());
}

// Largest luminance step between neighbouring pixels that are both inside the object and
// away from its silhouette (black background).
double largestInnerStep(const Image& im) {
    auto inside = [&](int x, int y) {
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) {
                const glm::u8vec4 c = im.at(std::clamp(x + dx, 0, im.width - 1),
                                            std::clamp(y + dy, 0, im.height - 1));
                if (c.r == 0 && c.g == 0 && c.b == 0)
                    return false;
            }
        return true;
    };
    double best = 0.0;
    for (int y = 0; y + 1 < im.height; ++y)
        for (int x = 0; x + 1 < im.width; ++x)
            if (inside(x, y)) {
                const double l = luminance(im.at(x, y));
                best = std::max({best, std::abs(l - luminance(im.at(x + 1, y))),
                                 std::abs(l - luminance(im.at(x, y + 1)))});
            }
    return best;
}

std::size_t silhouetteDifference(const Image& a, const Image& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        const bool ia = a.pixels[i] | a.pixels[i + 1] | a.pixels[i + 2];
        const bool ib = b.pixels[i] | b.pixels[i + 1] | b.pixels[i + 2];
        n += ia != ib;
    }
    return n;
}

} // namespace

VsOrFsResult vsOrFs(Shading shading, const fs::path& folder) {
    ensureFolder(folder);
    GlRenderer r;
    VsOrFsResult result{shading, false, "", ""};
    std::vector<Panel> panels;
    char buf[256];
    int brighterAt = 0; // light heights at which the centre beats every vertex
    double firstCentre = 0.0, lastCentre = 0.0, firstVertex = 0.0, lastVertex = 0.0;
    for (float h : HEIGHTS) {
        const Scene s = squareUnderLight(h, shading, 1, SIZE);
        const Image im = r.render(s);
        const glm::ivec2 c = pixelOf(s, {0, 0, 0});
        double corners = 0.0;
        for (glm::vec3 v :
             {glm::vec3(-1, -1, 0), glm::vec3(1, -1, 0), glm::vec3(1, 1, 0), glm::vec3(-1, 1, 0)}) {
            // Two pixels inside the square from the vertex, towards the centre.
            glm::ivec2 p = pixelOf(s, v);
            p.x += p.x < c.x ? 2 : -2;
            p.y += p.y < c.y ? 2 : -2;
            corners = std::max(corners, luminance(im.at(p.x, p.y)));
        }
        const double centre = luminance(im.at(c.x, c.y));
        brighterAt += centre > corners + SLACK;
        if (h == HEIGHTS[0]) {
            firstCentre = centre;
            firstVertex = corners;
        }
        lastCentre = centre;
        lastVertex = corners;
        std::snprintf(buf, sizeof buf,
                      "  light %.2f above the centre: centre %.1f, brightest vertex %.1f "
                      "(0-255)%s\n",
                      h, centre, corners, centre > corners + SLACK ? "  <- centre brighter" : "");
        result.report += buf;
        std::snprintf(buf, sizeof buf, "h=%.2f c=%.0f v=%.0f", h, centre, corners);
        panels.push_back({im, buf});
    }
    result.perFragment = brighterAt > 0;
    const int heights = int(std::size(HEIGHTS));
    const float h0 = HEIGHTS[0], h1 = HEIGHTS[heights - 1];
    std::string& a = result.answer;
    if (result.perFragment) {
        std::snprintf(buf, sizeof buf,
                      "The centre pixel is brighter than the brightest vertex pixel at %d of the "
                      "%d heights (%.1f against %.1f with the light %.2f above, %.1f against "
                      "%.1f at %.2f). ",
                      brighterAt, heights, firstCentre, firstVertex, h0, lastCentre, lastVertex,
                      h1);
        a = buf;
        a += "Colours interpolated from the vertices can never be brighter than all of them, so "
             "this mode computes the colour at each fragment: the point under the light keeps "
             "N.L = 1 and its highlight, whatever the height";
        std::snprintf(buf, sizeof buf,
                      " (its pixel changes by only %.1f levels, while the vertices, seeing the "
                      "light at a growing angle, fall by %.1f).\n",
                      std::abs(firstCentre - lastCentre), firstVertex - lastVertex);
        a += buf;
    } else {
        std::snprintf(buf, sizeof buf,
                      "The centre pixel is never brighter than the brightest vertex pixel "
                      "(%.1f against %.1f with the light %.2f above, %.1f against %.1f at "
                      "%.2f), and as the light approaches it darkens with the vertices "
                      "(%.1f -> %.1f) instead of staying lit. ",
                      firstCentre, firstVertex, h0, lastCentre, lastVertex, h1, firstCentre,
                      lastCentre);
        a = buf;
        a += "Its colour is interpolated from the vertices' colours, so this mode computes the "
             "colour per vertex: the point under the light, where N.L = 1, is never lit as "
             "such.\n";
    }
    const Composite comp =
        composePanels(panels, std::string("llum ") + toString(shading) + ": centre vs vertices");
    writePng(comp.image, folder / (std::string("vs-or-fs-") + toString(shading) + ".png"));
    return result;
}

std::string smoothing(const fs::path& folder) {
    ensureFolder(folder);
    GlRenderer r;
    std::vector<Panel> panels;
    std::string text;
    char buf[400];
    // Lit per fragment (phong) in every panel, so that the normals are the only difference: per
    // vertex (Gouraud) a coarse sphere's highlight would come and go with its normals too.
    for (const char* model : {"cube", "sphere"}) {
        const Image face = r.render(objectScene(model, SMOOTHING_SHADING, NormalsMode::Face, SIZE));
        const Image vertex =
            r.render(objectScene(model, SMOOTHING_SHADING, NormalsMode::Vertex, SIZE));
        const double stepFace = largestInnerStep(face), stepVertex = largestInnerStep(vertex);
        const double changed = compareImages(face, vertex, 0).meanDiff;
        std::snprintf(buf, sizeof buf,
                      "  %s: the largest brightness step between neighbouring pixels inside it is "
                      "%.0f with face normals and %.0f with vertex normals (0-255; a step is an "
                      "edge seen in the shading); the mean change is %.1f levels a pixel; "
                      "silhouette pixels that differ: %zu (the geometry is the same).\n",
                      model, stepFace, stepVertex, changed, silhouetteDifference(face, vertex));
        text += buf;
        panels.push_back({face, std::string(model) + ": face N"});
        panels.push_back({vertex, std::string(model) + ": vertex N"});
    }
    text += "  All four lit per fragment: phong shading, the normals the only difference.\n";
    text += "  Answer: smoothing is needed when a curved surface is approximated by flat facets "
            "(the sphere): vertex normals remove the steps at its edges. A model that really "
            "is faceted (the cube) must keep face normals: smoothed, its sharp edges blur and "
            "its flat faces shade as if curved. It needs one normal per vertex (the "
            "normalised sum of the adjacent faces' normals, computed once on the CPU), no "
            "extra work in the VS or FS, and works because rasterisation interpolates across "
            "the triangle; the silhouette does not change.\n";
    writePng(composePanels(panels, SMOOTHING_TITLE, 2).image, folder / "smoothing.png");
    return text;
}

std::string cost(const fs::path& folder, bool full) {
    ensureFolder(folder);
    GlRenderer r;
    const SweepConfig config = full ? SweepConfig{} : SweepConfig::quick();
    const std::vector<SweepRow> rows = runSweep(config, r);
    writeFileAtomically(folder / "cost.csv", sweepCsv(rows));
    const Plot plot = sweepPlot(rows);
    writeFileAtomically(folder / "cost.svg", plot.svg());
    writePng(plot.png(), folder / "cost.png");
    std::string text;
    char buf[400];
    // The biggest triangles at the largest resolution: where the fragment stage dominates.
    const SweepRow* g = nullptr;
    const SweepRow* p = nullptr;
    for (const SweepRow& row : rows)
        if (row.resolution == config.resolutions.back() && row.lights == 8 && row.triangles == 2) {
            (row.shading == Shading::Gouraud ? g : p) = &row;
        }
    if (g && p) {
        std::snprintf(
            buf, sizeof buf,
            "  %dx%d, 2 triangles, 8 lights: phong/gouraud frame time %s (gouraud %.2f ms, "
            "phong %.2f ms, medians); lighting runs %llu times per vertex-lit frame (VS) but "
            "%llu times per fragment-lit frame (FS)%s\n",
            g->resolution, g->resolution, describeInterval(p->ratio).c_str(), g->frameMs,
            p->frameMs,
            (unsigned long long)(g->queried.available ? g->queried.vertex : g->computedVertex),
            (unsigned long long)(p->queried.available ? p->queried.fragment : p->coveredPixels),
            g->queried.available ? " (driver counters)" : " (computed)");
        text += buf;
        if (p->deferredMs) {
            std::snprintf(buf, sizeof buf,
                          "  Beside it, not the lecture's pipeline: the same phong frame lit once "
                          "per covered pixel (deferred, GlRenderer::setDeferredLighting), "
                          "%.2f ms\n",
                          *p->deferredMs);
            text += buf;
        }
    }
    text +=
        "  Answer: the formula is the same, but in the FS it is evaluated once per covered "
        "pixel instead of once per vertex, and a triangle covers many pixels; the VS also "
        "has to pass N, V and the material on to be interpolated. Per-fragment lighting "
        "stops being dearer only when triangles are smaller than pixels. Verdicts below rest on "
        "the 95% interval of the median phong/gouraud ratio of interleaved frames; a "
        "difference within 15% counts as none, and an interval that reaches within 5% of "
        "that 15% is borderline:\n";
    text += describeCrossovers(crossovers(rows));
    return text;
}

} // namespace llum::lecture

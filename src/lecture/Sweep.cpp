#include "llum/lecture/Sweep.h"
#include "llum/lecture/LectureScenes.h"

#include "llum/SceneLoader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

namespace llum::lecture {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Scene gridScene(int side, int lights, int resolution) {
    Scene s;
    s.camera.projection = Projection::Orthographic;
    s.camera.height = 2.0f; // the square [-1,1]^2 fills the image exactly
    s.camera.eye = {0.0f, 0.0f, 2.0f};
    s.ambient = glm::vec3(0.15f);
    for (int i = 0; i < lights; ++i) {
        Light l;
        const float a = 6.2831853f * float(i) / float(lights);
        l.position = lights == 1 ? glm::vec3(0.2f, 0.1f, 0.6f)
                                 : glm::vec3(0.6f * std::cos(a), 0.6f * std::sin(a), 0.6f);
        l.color = glm::vec3(1.0f / float(lights));
        s.lights.push_back(l);
    }
    s.image.width = s.image.height = resolution;
    s.image.background = {1.0f, 0.0f, 1.0f};
    s.objects.push_back(lectureSquare(side));
    return s;
}

std::uint64_t coveredPixels(GlRenderer& r, Scene scene) {
    scene.shading = Shading::None; // kd only: never the magenta background
    r.draw(scene);
    const Image im = r.readback();
    std::uint64_t n = 0;
    for (std::size_t i = 0; i < im.pixels.size(); i += 4)
        if (!(im.pixels[i] == 255 && im.pixels[i + 1] == 0 && im.pixels[i + 2] == 255))
            ++n;
    return n;
}

} // namespace

SweepConfig SweepConfig::quick() {
    SweepConfig c;
    c.resolutions = {32, 128};
    c.gridSides = {1, 32, 316};
    c.frames = 3;
    return c;
}

std::vector<SweepRow> runSweep(const SweepConfig& config, GlRenderer& r,
                               const std::function<void(const SweepRow&)>& progress) {
    std::vector<SweepRow> rows;
    for (int side : config.gridSides)
        for (int lights : config.lightCounts) {
            Scene scene = gridScene(side, lights, config.resolutions.front());
            r.upload(scene);
            for (int res : config.resolutions) {
                scene.image.width = scene.image.height = res;
                const std::uint64_t covered = coveredPixels(r, scene);
                for (Shading sh : {Shading::Gouraud, Shading::Phong}) {
                    scene.shading = sh;
                    SweepRow row;
                    row.resolution = res;
                    row.triangles = scene.objects[0].mesh.triangleCount();
                    row.vertices = scene.objects[0].mesh.vertexCount();
                    row.shading = sh;
                    row.lights = lights;
                    row.computedVertex = row.vertices;
                    row.computedIndices = 3 * row.triangles;
                    row.coveredPixels = covered;
                    r.draw(scene); // warm-up: compiles the program
                    r.finish();
                    r.beginInvocationCount();
                    r.draw(scene);
                    row.queried = r.endInvocationCount();
                    std::vector<double> times;
                    for (int f = 0; f < config.frames; ++f) {
                        const auto t0 = Clock::now();
                        r.draw(scene);
                        r.finish();
                        times.push_back(
                            std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
                    }
                    row.frameMs = median(times);
                    rows.push_back(row);
                    if (progress)
                        progress(row);
                }
            }
        }
    return rows;
}

std::vector<Crossover> crossovers(const std::vector<SweepRow>& rows) {
    // (resolution, lights) -> triangles -> (gouraud ms, phong ms)
    std::map<std::pair<int, int>, std::map<std::size_t, std::pair<double, double>>> t;
    // (resolution, lights) -> triangles -> (gouraud VS invocations, phong FS invocations)
    std::map<std::pair<int, int>, std::map<std::size_t, std::pair<double, double>>> work;
    for (const SweepRow& r : rows) {
        auto& cell = t[{r.resolution, r.lights}][r.triangles];
        (r.shading == Shading::Gouraud ? cell.first : cell.second) = r.frameMs;
        auto& w = work[{r.resolution, r.lights}][r.triangles];
        if (r.shading == Shading::Gouraud)
            w.first = double(r.queried.available ? r.queried.vertex : r.computedVertex);
        else
            w.second = double(r.queried.available ? r.queried.fragment : r.coveredPixels);
    }
    std::vector<Crossover> out;
    for (const auto& [key, byTriangles] : t) {
        Crossover c{key.first, key.second, 0, 0.0, 0, 0, 0.0};
        if (!byTriangles.empty()) {
            const auto& last = *byTriangles.rbegin();
            c.largestMesh = last.first;
            c.ratioAtLargest =
                last.second.first > 0.0 ? last.second.second / last.second.first : 0.0;
        }
        // From the largest mesh down: the crossover is where phong stays no dearer for every
        // larger mesh too (a single tiny frame can come out either way in the noise).
        for (auto it = work[key].rbegin();
             it != work[key].rend() && it->second.second <= it->second.first; ++it)
            c.countTriangles = it->first;
        for (auto it = byTriangles.rbegin();
             it != byTriangles.rend() && it->second.second <= it->second.first; ++it)
            c.triangles = it->first;
        c.trianglesPerPixel = double(c.triangles) / (double(key.first) * key.first);
        out.push_back(c);
    }
    return out;
}

std::string sweepCsv(const std::vector<SweepRow>& rows) {
    std::string s = "resolution,triangles,vertices,shading,lights,frame_ms,vs_invocations_query,"
                    "fs_invocations_query,query_available,vertices_computed,indices_computed,"
                    "covered_pixels_computed\n";
    char buf[320];
    for (const SweepRow& r : rows) {
        std::snprintf(buf, sizeof buf, "%d,%zu,%zu,%s,%d,%.3f,%llu,%llu,%d,%llu,%llu,%llu\n",
                      r.resolution, r.triangles, r.vertices, toString(r.shading), r.lights,
                      r.frameMs, (unsigned long long)r.queried.vertex,
                      (unsigned long long)r.queried.fragment, r.queried.available ? 1 : 0,
                      (unsigned long long)r.computedVertex, (unsigned long long)r.computedIndices,
                      (unsigned long long)r.coveredPixels);
        s += buf;
    }
    return s;
}

Plot sweepPlot(const std::vector<SweepRow>& rows) {
    Plot p;
    p.title = "phong / gouraud frame time";
    p.xLabel = "triangles";
    p.yLabel = "ratio (log)";
    p.logX = true;
    p.logY = true;
    const glm::vec3 colours[] = {{0.1f, 0.4f, 0.8f}, {0.85f, 0.35f, 0.1f}, {0.2f, 0.6f, 0.2f},
                                 {0.6f, 0.2f, 0.6f}, {0.4f, 0.4f, 0.4f},   {0.8f, 0.7f, 0.1f}};
    std::map<std::pair<int, int>, std::map<std::size_t, std::pair<double, double>>> t;
    for (const SweepRow& r : rows) {
        auto& cell = t[{r.lights, r.resolution}][r.triangles];
        (r.shading == Shading::Gouraud ? cell.first : cell.second) = r.frameMs;
    }
    int i = 0;
    for (const auto& [key, byTriangles] : t) {
        Series s;
        s.name = std::to_string(key.second) + "^2, " + std::to_string(key.first) +
                 (key.first == 1 ? " light" : " lights");
        s.color = colours[i++ % 6] * (key.first == 1 ? 1.0f : 0.6f);
        for (const auto& [tri, ms] : byTriangles)
            if (ms.first > 0.0)
                s.points.push_back({double(tri), ms.second / ms.first});
        p.series.push_back(s);
    }
    Series one{"equal cost", {}, {0.0f, 0.0f, 0.0f}};
    if (!p.series.empty() && !p.series[0].points.empty()) {
        one.points = {{p.series[0].points.front().first, 1.0},
                      {p.series[0].points.back().first, 1.0}};
        p.series.push_back(one);
    }
    return p;
}

std::string describeCrossovers(const std::vector<Crossover>& cs) {
    std::string s;
    char buf[256];
    for (const Crossover& c : cs) {
        if (c.triangles == 0)
            std::snprintf(buf, sizeof buf,
                          "  %4dx%-4d %d light%s: phong dearer at every mesh size measured "
                          "(phong/gouraud %.2f at %zu triangles)\n",
                          c.resolution, c.resolution, c.lights, c.lights == 1 ? " " : "s",
                          c.ratioAtLargest, c.largestMesh);
        else
            std::snprintf(buf, sizeof buf,
                          "  %4dx%-4d %d light%s: phong no dearer from %zu triangles (%.2f "
                          "triangles per pixel; phong/gouraud %.2f at %zu triangles)\n",
                          c.resolution, c.resolution, c.lights, c.lights == 1 ? " " : "s",
                          c.triangles, c.trianglesPerPixel, c.ratioAtLargest, c.largestMesh);
        s += buf;
        if (c.countTriangles == 0)
            std::snprintf(buf, sizeof buf,
                          "            by work: phong lights more fragments than gouraud lights "
                          "vertices at every mesh size\n");
        else
            std::snprintf(buf, sizeof buf,
                          "            by work: phong lights no more fragments than gouraud "
                          "lights vertices from %zu triangles\n",
                          c.countTriangles);
        s += buf;
    }
    return s;
}

} // namespace llum::lecture

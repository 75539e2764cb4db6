#include "llum/lecture/Sweep.h"
#include "llum/lecture/LectureScenes.h"
#include "llum/lecture/RatioInterval.h"

#include "llum/scene/SceneLoader.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

namespace llum::lecture {

namespace {

using Clock = std::chrono::steady_clock;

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

double timedFrame(GlRenderer& r, const Scene& scene) {
    const auto t0 = Clock::now();
    r.draw(scene);
    r.finish();
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// One cell's gouraud and phong frames in turns (the order swapped each round, so neither
// mode always follows the other), until the ratio's interval is narrow or the budget spent.
// Phong lit deferred is timed in the same rounds, after the pair (it is not in the ratio).
void timeCell(const SweepConfig& config, GlRenderer& r, Scene& scene, SweepRow& g, SweepRow& p) {
    std::vector<double> gMs, pMs, dMs;
    const bool deferred = r.hasDeferredLighting();
    const auto frame = [&](Shading shading, std::vector<double>& into) {
        scene.shading = shading;
        into.push_back(timedFrame(r, scene));
    };
    const auto start = Clock::now();
    RatioInterval ratio;
    for (int round = 0; round < std::max(config.maxPairs, config.minPairs); ++round) {
        if (round % 2) {
            frame(Shading::Phong, pMs);
            frame(Shading::Gouraud, gMs);
        } else {
            frame(Shading::Gouraud, gMs);
            frame(Shading::Phong, pMs);
        }
        if (deferred) {
            r.setDeferredLighting(true, true);
            frame(Shading::Phong, dMs);
            r.setDeferredLighting(false);
        }
        if (round + 1 < config.minPairs)
            continue;
        ratio = ratioInterval(gMs, pMs);
        const double spent =
            std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        if (isNarrow(ratio, config.narrowWidth) || spent >= config.budgetMs)
            break;
    }
    g.frameMs = median(gMs);
    p.frameMs = median(pMs);
    if (!dMs.empty())
        p.deferredMs = median(dMs);
    g.ratio = p.ratio = ratio;
}

} // namespace

SweepConfig SweepConfig::quick() {
    SweepConfig c;
    c.resolutions = {32, 128};
    c.gridSides = {1, 32, 316};
    c.budgetMs = 3000.0;
    return c;
}

std::vector<SweepRow> runSweep(const SweepConfig& config, GlRenderer& r,
                               const std::function<void(const SweepRow&)>& progress) {
    std::vector<SweepRow> rows;
    // The lecture's pipeline: phong lit per fragment as drawn (deferred only beside it).
    struct Forward {
        GlRenderer& r;
        explicit Forward(GlRenderer& renderer) : r(renderer) { r.setDeferredLighting(false); }
        ~Forward() { r.setDeferredLighting(true); }
    } forward(r);
    for (int side : config.gridSides)
        for (int lights : config.lightCounts) {
            Scene scene = gridScene(side, lights, config.resolutions.front());
            r.upload(scene);
            for (int res : config.resolutions) {
                scene.image.width = scene.image.height = res;
                const std::uint64_t covered = r.coveredPixels(scene);
                SweepRow rowOf[2];
                for (int m = 0; m < 2; ++m) {
                    scene.shading = m == 0 ? Shading::Gouraud : Shading::Phong;
                    SweepRow& row = rowOf[m];
                    row.resolution = res;
                    row.triangles = scene.objects[0].mesh.triangleCount();
                    row.vertices = scene.objects[0].mesh.vertexCount();
                    row.shading = scene.shading;
                    row.lights = lights;
                    row.computedVertex = row.vertices;
                    row.computedIndices = 3 * row.triangles;
                    row.coveredPixels = covered;
                    r.draw(scene); // warm-up: compiles the program
                    r.finish();
                    r.beginInvocationCount();
                    r.draw(scene);
                    row.queried = r.endInvocationCount();
                }
                timeCell(config, r, scene, rowOf[0], rowOf[1]);
                for (const SweepRow& row : rowOf) {
                    rows.push_back(row);
                    if (progress)
                        progress(row);
                }
            }
        }
    return rows;
}

std::vector<Crossover> crossovers(const std::vector<SweepRow>& rows) {
    // (resolution, lights) -> triangles -> the cell's interval (both rows hold it)
    std::map<std::pair<int, int>, std::map<std::size_t, RatioInterval>> t;
    // (resolution, lights) -> triangles -> (gouraud VS invocations, phong FS invocations)
    std::map<std::pair<int, int>, std::map<std::size_t, std::pair<double, double>>> work;
    for (const SweepRow& r : rows) {
        t[{r.resolution, r.lights}][r.triangles] = r.ratio;
        auto& w = work[{r.resolution, r.lights}][r.triangles];
        if (r.shading == Shading::Gouraud)
            w.first = double(r.queried.available ? r.queried.vertex : r.computedVertex);
        else
            w.second = double(r.queried.available ? r.queried.fragment : r.coveredPixels);
    }
    std::vector<Crossover> out;
    for (const auto& [key, byTriangles] : t) {
        Crossover c;
        c.resolution = key.first;
        c.lights = key.second;
        for (const auto& [tri, ratio] : byTriangles)
            c.meshes.push_back({tri, ratio, costVerdict(ratio)});
        if (!c.meshes.empty()) {
            c.largestMesh = c.meshes.back().triangles;
            c.atLargest = c.meshes.back().ratio;
        }
        // From the largest mesh down: the crossover is where phong is not shown dearer for
        // every larger mesh too.
        for (auto it = work[key].rbegin();
             it != work[key].rend() && it->second.second <= it->second.first; ++it)
            c.countTriangles = it->first;
        for (auto it = c.meshes.rbegin();
             it != c.meshes.rend() && it->verdict != CostVerdict::Dearer; ++it)
            c.triangles = it->triangles;
        c.trianglesPerPixel = double(c.triangles) / (double(key.first) * key.first);
        out.push_back(c);
    }
    return out;
}

std::string sweepCsv(const std::vector<SweepRow>& rows) {
    std::string s = "resolution,triangles,vertices,shading,lights,frame_ms,vs_invocations_query,"
                    "fs_invocations_query,query_available,vertices_computed,indices_computed,"
                    "covered_pixels_computed,ratio_median,ratio_low,ratio_high,ratio_confidence,"
                    "pairs,phong_deferred_ms\n";
    char buf[400];
    for (const SweepRow& r : rows) {
        std::snprintf(buf, sizeof buf,
                      "%d,%zu,%zu,%s,%d,%.3f,%llu,%llu,%d,%llu,%llu,%llu,%.4f,%.4f,%.4f,%.4f,%zu,",
                      r.resolution, r.triangles, r.vertices, toString(r.shading), r.lights,
                      r.frameMs, (unsigned long long)r.queried.vertex,
                      (unsigned long long)r.queried.fragment, r.queried.available ? 1 : 0,
                      (unsigned long long)r.computedVertex, (unsigned long long)r.computedIndices,
                      (unsigned long long)r.coveredPixels, r.ratio.median, r.ratio.low,
                      r.ratio.high, r.ratio.confidence, r.ratio.pairs);
        s += buf;
        if (r.deferredMs) {
            std::snprintf(buf, sizeof buf, "%.3f", *r.deferredMs);
            s += buf;
        }
        s += '\n';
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
    std::map<std::pair<int, int>, std::map<std::size_t, double>> t;
    for (const SweepRow& r : rows)
        t[{r.lights, r.resolution}][r.triangles] = r.ratio.median;
    int i = 0;
    for (const auto& [key, byTriangles] : t) {
        Series s;
        s.name = std::to_string(key.second) + "^2, " + std::to_string(key.first) +
                 (key.first == 1 ? " light" : " lights");
        s.color = colours[i++ % 6] * (key.first == 1 ? 1.0f : 0.6f);
        for (const auto& [tri, ratio] : byTriangles)
            if (ratio > 0.0)
                s.points.push_back({double(tri), ratio});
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

std::string verdictSentence(const Crossover& c) {
    if (c.meshes.empty())
        return "nothing measured";
    char buf[200];
    if (c.triangles == 0) {
        const bool everywhere =
            std::all_of(c.meshes.begin(), c.meshes.end(),
                        [](const MeshVerdict& m) { return m.verdict == CostVerdict::Dearer; });
        if (everywhere)
            return "phong dearer at every mesh size measured";
        std::snprintf(buf, sizeof buf, "phong dearer at the largest mesh measured (%zu triangles)",
                      c.largestMesh);
        return buf;
    }
    if (c.triangles == c.meshes.front().triangles)
        return "phong not shown dearer at any mesh size measured";
    std::snprintf(buf, sizeof buf,
                  "phong not shown dearer from %zu triangles (%.2f triangles per pixel)",
                  c.triangles, c.trianglesPerPixel);
    return buf;
}

std::string describeCrossovers(const std::vector<Crossover>& cs) {
    std::string s;
    char buf[256];
    for (const Crossover& c : cs) {
        std::snprintf(buf, sizeof buf, "  %4dx%-4d %d light%s: ", c.resolution, c.resolution,
                      c.lights, c.lights == 1 ? " " : "s");
        s += buf + verdictSentence(c) + "\n";
        for (const MeshVerdict& m : c.meshes) {
            std::snprintf(buf, sizeof buf, "            %9zu triangles: phong/gouraud %s: %s\n",
                          m.triangles, describeInterval(m.ratio).c_str(), toString(m.verdict));
            s += buf;
        }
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

#include "ViewRenderer.h"

#include "llum/check/StudentServer.h"
#include "llum/core/Error.h"
#include "llum/lab/SceneSync.h"

#include "llum/check/StudentShaders.h"
#include "llum/check/StudentTools.h"

#include <algorithm>
#include <chrono>
#include <utility>

namespace llum::viewer {

ViewRenderer::ViewRenderer() : renderer_(UseCurrentContext{}) {}

ViewRenderer::~ViewRenderer() = default;

void ViewRenderer::sync(lab::Session& s) {
    lab::syncScene(
        s,
        [&] {
            ++geometryVersion_;
            renderer_.upload(s.scene);
        },
        [&](std::size_t i) {
            renderer_.uploadObject(s.scene, i);
            ++geometryVersion_;
        });
}

void ViewRenderer::draw(lab::Session& s, int width, int height, bool keep,
                        check::StudentServer* yours, const Light* referenceLight,
                        const Image* watch) {
    Scene& scene = s.scene;
    const int n = s.split.views();
    const int w = std::max(1, width / n);
    const Shading shading = scene.shading;
    const ImageSettings image = scene.image;
    scene.image.width = w;
    scene.image.height = std::max(1, height);
    const bool heat = s.split.enabled && s.split.heatMap;
    auto isYours = [&](int v) { return s.split.isYours(v); };
    const bool anyYours = isYours(0) || (n > 1 && isYours(1));
    // The student's process draws this frame's scene while the reference sides are drawn here;
    // the frame then waits for its image (each frame shows its own: scripts, screenshots and
    // benchmarks are deterministic).
    auto start = std::chrono::steady_clock::now();
    bool sent = false;
    if (anyYours && yours && !watch) {
        std::vector<Light> lights = check::studentLights(scene);
        std::swap(scene.lights, lights);
        sent = yours->send(scene, geometryVersion_); // the request is written out here
        std::swap(scene.lights, lights);
    }
    yoursSeconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (int v = 0; v < std::min(n, 2); ++v) {
        if (isYours(v))
            continue;
        scene.shading = s.split.shading(v, shading);
        std::vector<Light> lights;
        if (referenceLight && yours)
            lights = std::exchange(scene.lights, {*referenceLight});
        renderer_.draw(scene);
        if (!lights.empty())
            scene.lights = std::move(lights);
        OverlayOptions overlays;
        overlays.wireframe = s.overlays.wireframe;
        overlays.vertexNormals = s.overlays.vertexNormals;
        overlays.faceNormals = s.overlays.faceNormals;
        overlays.lightMarkers = s.overlays.lightMarkers;
        overlays.normalScale = s.overlays.normalScale;
        layer_.drawOverlays(scene, overlays);
        if (keep || heat)
            views_[std::size_t(v)] = renderer_.readback();
        layer_.blitTo(0, v * w, 0);
    }
    if (anyYours && watch) {
        Image shown = *watch;
        if (shown.width != w || shown.height != scene.image.height)
            shown = lab::backgroundImage(w, scene.image.height, image.background);
        for (int v = 0; v < std::min(n, 2); ++v)
            if (isYours(v)) {
                views_[std::size_t(v)] = shown;
                blit_.show(shown, 0, v * w, 0);
            }
    } else if (anyYours) {
        start = std::chrono::steady_clock::now();
        if (std::optional<Image> img =
                sent ? yours->receive(check::FRAME_SECONDS, check::TRIAL_SECONDS) : std::nullopt) {
            lastYours_ = std::move(*img);
            lastIsStudents_ = true;
        }
        if (!lastIsStudents_ || lastYours_.width != w || lastYours_.height != scene.image.height) {
            lastIsStudents_ = false;
            lastYours_ = lab::backgroundImage(w, scene.image.height, image.background);
        }
        for (int v = 0; v < std::min(n, 2); ++v)
            if (isYours(v)) {
                views_[std::size_t(v)] = lastYours_;
                blit_.show(lastYours_, 0, v * w, 0);
                s.yoursImages[std::size_t(v)] = lastYours_; // for the inspector
            }
        yoursSeconds_ +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    scene.shading = shading;
    scene.image = image;
    if (heat) {
        lab::HeatMapView h = lab::heatMapView(views_[0], views_[1]);
        heatMax_ = h.maxDiff;
        heat_ = std::move(h.image);
        blit_.show(heat_, 0, 2 * w, 0);
    }
    if (!keep)
        return;
    std::vector<const Image*> shown;
    std::vector<std::string> labels;
    for (int v = 0; v < n; ++v) {
        shown.push_back(v < 2 ? &views_[std::size_t(v)] : &heat_);
        labels.push_back(s.viewLabel(v));
    }
    composite_ = lab::composeViews(shown, w, width, height, image.background, labels);
}

} // namespace llum::viewer

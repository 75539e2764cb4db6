#include "ViewRenderer.h"

#include "llum/check/StudentServer.h"
#include "llum/core/Error.h"
#include "llum/lab/Controls.h"
#include "llum/scene/SceneLoader.h"

#include "llum/check/StudentShaders.h"
#include "llum/check/StudentTools.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <utility>

namespace llum::viewer {

ViewRenderer::ViewRenderer() : renderer_(UseCurrentContext{}) {}

ViewRenderer::~ViewRenderer() {
    if (textureFbo_ != 0)
        glDeleteFramebuffers(1, &textureFbo_);
    if (texture_ != 0)
        glDeleteTextures(1, &texture_);
}

void ViewRenderer::sync(lab::Session& s) {
    const std::vector<std::size_t> changed = lab::settleEdits(s); // throws before any changes
    if (std::exchange(s.reuploadAll, false)) {
        ++geometryVersion_;
        renderer_.upload(s.scene);
        return;
    }
    for (const std::size_t i : changed) {
        renderer_.uploadObject(s.scene, i);
        ++geometryVersion_;
    }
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
                showImage(shown, v * w, 0);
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
                showImage(lastYours_, v * w, 0);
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
        showImage(heat_, 2 * w, 0);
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

// The heat map is computed on the CPU from the two views read back, and the student's view is
// read back from its own framebuffer; each reaches the window through a texture (rewritten in
// place while the size holds) and a flipping blit.
void ViewRenderer::showImage(const Image& img, int x, int y) {
    if (texture_ == 0) {
        glGenTextures(1, &texture_);
        glGenFramebuffers(1, &textureFbo_);
    }
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (textureWidth_ != img.width || textureHeight_ != img.height) {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, img.pixels.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        textureWidth_ = img.width;
        textureHeight_ = img.height;
        glBindFramebuffer(GL_READ_FRAMEBUFFER, textureFbo_);
        glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_,
                               0);
    } else {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE,
                        img.pixels.data());
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, textureFbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    // The image's row 0 is the top, the window's the bottom: the blit flips it.
    glBlitFramebuffer(0, 0, img.width, img.height, x, y + img.height, x + img.width, y,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

} // namespace llum::viewer

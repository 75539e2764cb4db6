#pragma once

#include "llum/lab/Session.h"

#include "llum/core/Image.h"
#include "llum/gl/GlRenderer.h"
#include "llum/gl/GlViewLayer.h"
#include "llum/gl/ImageBlit.h"

#include <array>
#include <cstdint>

namespace llum::check {
class StudentServer;
}

namespace llum::viewer {

/// Draws the 3D area of the window with llum's GlRenderer on the window's context: each
/// view rendered into the renderer's own framebuffer (the pixels `llum render` gives),
/// overlays on top, then copied into the window. Split views share one framebuffer size,
/// so nothing is reallocated from frame to frame.
using lab::LABEL_PAD, lab::LABEL_X, lab::LABEL_Y; ///< llum/lab/SplitViews.h

class ViewRenderer {
  public:
    ViewRenderer();
    ~ViewRenderer();
    ViewRenderer(const ViewRenderer&) = delete;
    ViewRenderer& operator=(const ViewRenderer&) = delete;

    /// Uploads what changed: the whole scene after setScene, else the objects that
    /// lab::settleEdits rebuilt or gave their material. Throws what buildObject throws, every
    /// object left as it was drawn before.
    void sync(lab::Session& state);

    /// Draws the views into the window's framebuffer at (0, 0), `width` x `height` pixels.
    /// With `keep`, image() is the 3D area as a screenshot shows it: split views carry their
    /// labels (a black box, white BitmapFont text), as the window shows them. A split side
    /// marked `yours` is drawn by `yours`, the student's program in its own process: the
    /// scene is sent before the other sides are drawn here and its image awaited after them,
    /// at most FRAME_SECONDS (StudentShaders.h). Without one, or when it fails, the last image
    /// it gave stays (the background when there is none of this size). With `referenceLight`
    /// the other sides are lit by it alone (the light a student's shader fixes). The scene's
    /// eye-space lights reach the student's program as the world lights they are under this
    /// camera (studentLights, StudentTools.h). With `watch` (a watched variable's image) the
    /// yours sides show it instead, and nothing is sent; an image of another size than the
    /// view shows the background.
    void draw(lab::Session& state, int width, int height, bool keep,
              check::StudentServer* yours = nullptr, const Light* referenceLight = nullptr,
              const Image* watch = nullptr);
    /// The last image of view 0 or 1 read back (always kept for a "yours" side and with the
    /// heat map; otherwise only with `keep`).
    /// Seconds the window spent so far on "yours" sides: sending the scene, waiting for the
    /// image after the other sides were drawn, showing it.
    double yoursSeconds() const { return yoursSeconds_; }
    const Image& view(int v) const { return views_[std::size_t(v)]; }

    const Image& image() const { return composite_; }
    /// The largest channel difference between the split halves in the last heat map.
    int heatMapMax() const { return heatMax_; }
    std::string deviceName() const { return renderer_.deviceName(); }

  private:
    GlRenderer renderer_;
    /// Counts the uploads: the student's program keeps its buffers while it holds.
    std::uint64_t geometryVersion_ = 1;
    GlViewLayer layer_{renderer_}; ///< overlays and the blit; destroyed before renderer_
    std::array<Image, 2> views_;
    Image lastYours_; ///< the student's last image, or the background
    bool lastIsStudents_ = false;
    Image heat_, composite_;
    int heatMax_ = 0;
    double yoursSeconds_ = 0.0;
    gl::ImageBlit blit_; ///< the heat map and the student's images into the window
};

} // namespace llum::viewer

#include "llum/gl/GlViewLayer.h"

#include "Overlays.h"
#include "llum/gl/RenderTarget.h"

#include "llum/core/Assert.h"

namespace llum {

struct GlViewLayer::Impl {
    gl::OverlayRenderer overlays; ///< its programs are built on first use
};

GlViewLayer::GlViewLayer(GlRenderer& renderer)
    : renderer_(renderer), impl_(std::make_unique<Impl>()) {}

GlViewLayer::~GlViewLayer() = default;

void GlViewLayer::drawOverlays(const Scene& scene, const OverlayOptions& overlays) {
    gl::RenderTarget* target = renderer_.lastTarget();
    LLUM_ASSERT(target != nullptr, "GlViewLayer::drawOverlays(): nothing has been drawn");
    target->bind();
    const float aspect = float(target->width()) / float(target->height());
    impl_->overlays.draw(scene, renderer_.overlayMeshes(scene), overlays, aspect);
}

void GlViewLayer::blitTo(unsigned framebuffer, int x, int y) {
    gl::RenderTarget* target = renderer_.lastTarget();
    LLUM_ASSERT(target != nullptr, "GlViewLayer::blitTo(): nothing has been drawn");
    target->blitTo(GLuint(framebuffer), x, y);
}

} // namespace llum

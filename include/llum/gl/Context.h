#pragma once

#include <memory>
#include <string>

namespace llum::gl {

/// A headless OpenGL 3.3 core context on EGL, current on the calling thread: Mesa's
/// surfaceless platform first (llvmpipe where there is no GPU), then EGL devices, then the
/// default display. Throws GlError with one line saying what failed.
class HeadlessContext {
  public:
    HeadlessContext();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent();
    /// "renderer (version)" of the context.
    std::string description() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace llum::gl

#include "llum/gl/Context.h"

#include "llum/core/Error.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace llum::gl {

namespace {

std::string eglErrorName(EGLint e) {
    switch (e) {
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    default: {
        char buf[32];
        std::snprintf(buf, sizeof buf, "0x%04x", unsigned(e));
        return buf;
    }
    }
}

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr)
        return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
            return true;
    return false;
}

// Tries the displays that need no window system, most specific first. Plain
// eglGetPlatformDisplay aborts in libepoxy before a display exists: use the EXT entry point.
EGLDisplay openDisplay(std::string& tried) {
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto tryInit = [&](EGLDisplay d, const char* what) -> bool {
        if (d == EGL_NO_DISPLAY)
            return false;
        EGLint major = 0, minor = 0;
        if (eglInitialize(d, &major, &minor))
            return true;
        tried += std::string(tried.empty() ? "" : "; ") + what + ": " + eglErrorName(eglGetError());
        return false;
    };
    if (hasExtension(clientExts, "EGL_MESA_platform_surfaceless") &&
        hasExtension(clientExts, "EGL_EXT_platform_base")) {
        EGLDisplay d =
            eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (tryInit(d, "surfaceless"))
            return d;
    }
    if (hasExtension(clientExts, "EGL_EXT_platform_device") &&
        hasExtension(clientExts, "EGL_EXT_device_enumeration")) {
        EGLint count = 0;
        eglQueryDevicesEXT(0, nullptr, &count);
        std::vector<EGLDeviceEXT> devices(std::size_t(std::max(count, 0)));
        if (count > 0 && eglQueryDevicesEXT(count, devices.data(), &count)) {
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d =
                    eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                if (tryInit(d, "device"))
                    return d;
            }
        }
    }
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (tryInit(d, "default display"))
        return d;
    if (tried.empty())
        tried = "no EGL display found";
    return EGL_NO_DISPLAY;
}

} // namespace

struct HeadlessContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
};

namespace {

// The live contexts on each display of the process. eglGetPlatformDisplay gives every caller
// the same display and eglTerminate releases every context on it, so the display is
// terminated when its last context goes (as before several renderers could live at once: a
// child forked after that starts from a terminated display, as llum check's children do).
std::mutex displaysMutex;
std::map<EGLDisplay, int> liveContexts;

void terminateUnlessUsed(EGLDisplay display) {
    const std::lock_guard<std::mutex> lock(displaysMutex);
    if (liveContexts[display] == 0)
        eglTerminate(display);
}

} // namespace

HeadlessContext::HeadlessContext() : impl_(std::make_unique<Impl>()) {
    std::string tried;
    impl_->display = openDisplay(tried);
    if (impl_->display == EGL_NO_DISPLAY)
        throw GlError("cannot open a headless EGL display (" + tried +
                      "): is an EGL driver installed (Debian: libegl-mesa0)?");
    auto fail = [this](const std::string& what) {
        const std::string msg = what + " (" + eglErrorName(eglGetError()) + ")";
        if (impl_->context != EGL_NO_CONTEXT)
            eglDestroyContext(impl_->display, impl_->context);
        terminateUnlessUsed(impl_->display);
        throw GlError(msg);
    };
    if (!eglBindAPI(EGL_OPENGL_API))
        fail("EGL cannot bind the desktop OpenGL API");

    // The default EGL_SURFACE_TYPE is EGL_WINDOW_BIT, which no surfaceless config has.
    const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                    EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint numConfigs = 0;
    if (!eglChooseConfig(impl_->display, configAttribs, &config, 1, &numConfigs) ||
        numConfigs == 0) {
        if (!hasExtension(eglQueryString(impl_->display, EGL_EXTENSIONS),
                          "EGL_KHR_no_config_context"))
            fail("EGL has no config for desktop OpenGL");
        config = EGL_NO_CONFIG_KHR; // all drawing goes to framebuffer objects anyway
    }

    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     3,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
    impl_->context = eglCreateContext(impl_->display, config, EGL_NO_CONTEXT, contextAttribs);
    if (impl_->context == EGL_NO_CONTEXT)
        fail("cannot create an OpenGL 3.3 core context: the driver gives less than OpenGL 3.3");
    // Surfaceless: all drawing goes to framebuffer objects.
    if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
        fail("cannot make the OpenGL context current without a surface");
    if (epoxy_gl_version() < 33) {
        const std::string version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        fail("llum needs OpenGL 3.3, the driver gives " + version);
    }
    const std::lock_guard<std::mutex> lock(displaysMutex);
    ++liveContexts[impl_->display];
}

HeadlessContext::~HeadlessContext() {
    if (eglGetCurrentContext() == impl_->context)
        eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(impl_->display, impl_->context);
    {
        const std::lock_guard<std::mutex> lock(displaysMutex);
        --liveContexts[impl_->display];
    }
    terminateUnlessUsed(impl_->display);
}

void HeadlessContext::makeCurrent() {
    if (eglGetCurrentContext() == impl_->context)
        return;
    if (!eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
        throw GlError("cannot make the OpenGL context current (" + eglErrorName(eglGetError()) +
                      ")");
}

std::string HeadlessContext::description() const {
    auto str = [](GLenum e) {
        const auto* s = reinterpret_cast<const char*>(glGetString(e));
        return std::string(s ? s : "?");
    };
    return str(GL_RENDERER) + " (OpenGL " + str(GL_VERSION) + ")";
}

} // namespace llum::gl

#pragma once

// llum_lab: what the keys and the mouse do to the lab's Session, for any window (the viewer's
// GLFW one, a script's pointer): the front end reports the pointer and the keys, this decides.
#include "llum/lab/Session.h"

#include <glm/vec2.hpp>

namespace llum::lab {

/// The pointer for one frame, in pixels of the 3D area (y down).
struct Pointer {
    glm::vec2 p{0.0f};
    bool left = false, middle = false, shift = false;
    double scroll = 0.0;    ///< wheel steps this frame
    bool overPanel = false; ///< the panel has the pointer: the 3D area ignores it
};

/// The mouse in the 3D area: a left drag orbits, a middle or shift drag pans, the wheel zooms,
/// a left drag that starts on a light's marker (with the markers shown) moves the light, and a
/// click that does not move inspects the pixel (Session::inspect).
class Mouse {
  public:
    void update(const Pointer& m, Session& s, int viewWidth, int viewHeight);

  private:
    int pickLight(const Session& s, const glm::vec2& p, int w, int h);
    void dragLight(Session& s, const glm::vec2& p, int w, int h);

    bool down_ = false, moved_ = false;
    glm::vec2 press_{0}, last_{0};
    int light_ = -1;
    float depth_ = 0.5f, offset_ = 0.0f;
};

/// What a key asks of the window beside changing the session.
enum class KeyAction { None, Screenshot, Quit };

/// The viewer's keys (docs/viewer.md), by their character: 1-4 the shading, R home, F frame,
/// O the projection, S the split, D the heat map, W wireframe, N vertex normals, L light
/// markers, H help, P a screenshot; KEY_ESCAPE quits.
KeyAction pressKey(Session& s, int key);
inline constexpr int KEY_ESCAPE = 256; ///< GLFW's, whose letter and digit keys are ASCII

} // namespace llum::lab

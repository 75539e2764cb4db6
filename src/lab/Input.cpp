#include "llum/lab/Input.h"

#include "llum/lab/CameraMoves.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace llum::lab {

void Mouse::update(const Pointer& m, Session& s, int viewWidth, int viewHeight) {
    const glm::vec2 p = m.p;
    const bool left = m.left, middle = m.middle, shift = m.shift;
    const bool inView =
        p.x >= 0 && p.y >= 0 && p.x < float(viewWidth) && p.y < float(viewHeight) && !m.overPanel;
    const int n = s.split.views(), w = std::max(1, viewWidth / n);
    if ((left || middle) && !down_ && inView) {
        down_ = true;
        moved_ = false;
        press_ = last_ = p;
        light_ = left && !shift ? pickLight(s, p, w, viewHeight) : -1;
    }
    if (!left && !middle && down_) {
        if (!moved_) {
            const int v = std::min(int(p.x) / w, n - 1);
            s.inspect(int(p.x) - v * w, int(p.y), v, viewWidth, viewHeight);
        }
        down_ = false;
    }
    if (down_) {
        const glm::vec2 d = p - last_;
        moved_ = moved_ || glm::length(p - press_) > 2.0f;
        if (light_ >= 0)
            dragLight(s, p, w, viewHeight);
        else if (middle || shift)
            camera::pan(s.scene.camera, d.x, d.y, viewHeight);
        else if (d != glm::vec2(0))
            camera::orbit(s.scene.camera, 0.4f * d.x, 0.4f * d.y);
        last_ = p;
    }
    if (m.scroll != 0.0 && inView)
        camera::zoom(s.scene.camera, float(std::pow(1.1, m.scroll)));
}

int Mouse::pickLight(const Session& s, const glm::vec2& p, int w, int h) {
    if (!s.overlays.lightMarkers)
        return -1;
    const float x = std::fmod(p.x, float(w));
    for (std::size_t i = 0; i < s.scene.lights.size(); ++i) {
        const Light& l = s.scene.lights[i];
        if (l.directional)
            continue;
        const glm::vec3 win =
            camera::project(s.scene.camera, camera::lightWorldPosition(s.scene.camera, l), w, h);
        if (win.z > 0 && win.z < 1 && glm::length(glm::vec2(win.x - x, win.y - p.y)) < 8.0f) {
            depth_ = win.z;
            offset_ = float(int(p.x) / w * w);
            return int(i);
        }
    }
    return -1;
}

void Mouse::dragLight(Session& s, const glm::vec2& p, int w, int h) {
    if (std::size_t(light_) >= s.scene.lights.size())
        return;
    Light& l = s.scene.lights[std::size_t(light_)];
    camera::placeLight(
        s.scene.camera, l,
        camera::unproject(s.scene.camera, glm::vec3(p.x - offset_, p.y, depth_), w, h));
    s.selectedLight = light_;
}

KeyAction pressKey(Session& s, int key) {
    switch (key) {
    case '1':
    case '2':
    case '3':
    case '4':
        s.scene.shading = Shading(key - '1');
        break;
    case 'R':
        s.scene.camera = s.home;
        break;
    case 'F':
        camera::frame(s.scene.camera, s.scene);
        break;
    case 'O':
        camera::setProjection(s.scene.camera, s.scene.camera.projection == Projection::Perspective
                                                  ? Projection::Orthographic
                                                  : Projection::Perspective);
        break;
    case 'S':
        s.split.enabled = !s.split.enabled;
        break;
    case 'D':
        s.split.heatMap = !s.split.heatMap;
        break;
    case 'W':
        s.overlays.wireframe = !s.overlays.wireframe;
        break;
    case 'N':
        s.overlays.vertexNormals = !s.overlays.vertexNormals;
        break;
    case 'L':
        s.overlays.lightMarkers = !s.overlays.lightMarkers;
        break;
    case 'H':
        s.help = !s.help;
        break;
    case 'P':
        return KeyAction::Screenshot;
    case KEY_ESCAPE:
        return KeyAction::Quit;
    default:
        break;
    }
    return KeyAction::None;
}

} // namespace llum::lab

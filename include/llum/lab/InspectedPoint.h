#pragma once

// llum_lab: the inspected point of both front ends (the viewer's inspector, the page's explain
// vectors): the point a click picked, kept in world space, relit with the scene's lights now,
// its arrows (N, v, L, R or H) projected into its view, and the labels' places.
#include "llum/core/Lighting.h"
#include "llum/core/Messages.h"
#include "llum/core/Scene.h"
#include "llum/soft/Explain.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace llum::lab {

/// The point the inspector picked, kept in world space so that its vectors follow the camera
/// and the lights: the fragment's point (phong), or the triangle's three vertices, where the
/// lecture's per-vertex shading computes the lighting (flat, gouraud).
struct InspectedPoint {
    int view = 0; ///< which view of a split was clicked
    Shading shading = Shading::Phong;
    glm::vec3 pixel{0.0f};          ///< the picked point, world
    std::vector<glm::vec3> points;  ///< where the lighting is computed, world
    std::vector<glm::vec3> normals; ///< unit N there, world
    std::vector<Material> materials;
    glm::vec3 weights{1.0f, 0.0f, 0.0f}; ///< per vertex: the pixel's perspective weights
    int provoking = 2;

    /// From explainPixel's answer for `scene` (the view's settings, its camera); nothing when
    /// the pixel shows the background or the shading computes no lighting.
    static std::optional<InspectedPoint> from(const PixelExplanation& e, const Scene& scene,
                                              int view);
    bool perVertex() const { return points.size() == 3; }
};

/// One arrow or label as drawn on screen (window pixels, y down), for tests.
struct VectorsLayout {
    struct Arrow {
        glm::vec2 from, to;
        char name[8];
        /// Its length on screen over that of an arrow as long lying across the view: near 0
        /// for a vector along the line of sight (v in perspective points at the eye).
        float onScreen = 1.0f;
        /// +1 when it points towards the viewer, -1 away (the eye-space z of its direction).
        int facing = 1;
        /// Drawn as the symbol of a vector seen end on (a dot in a circle towards the viewer,
        /// a cross away) instead of a line too short to read.
        bool endOn() const { return onScreen < END_ON; }
        static constexpr float END_ON = 0.3f;
    };
    std::vector<Arrow> arrows;
    glm::vec2 pixel{0.0f}; ///< the marker
    bool visible = false;  ///< the point is in front of the camera
};

/// A label's box on screen (window pixels, y down).
struct LabelBox {
    glm::vec2 min, size;
    bool shown = true; ///< false: placeLabels found no free place in the view for it
};

/// Each box moved down, in order, until it overlaps none placed before it (with `gap` pixels
/// between): the per-vertex values of a small triangle's three corners, readable.
std::vector<LabelBox> stackLabels(std::vector<LabelBox> boxes, float gap = 2.0f);

/// The labels of one view of a split, inside it and apart: each box first moved into the view
/// [viewMin, viewMax) (a box wider or taller than the view at its left or top), then stacked
/// (stackLabels); one pushed past the bottom takes the free place nearest to where it was
/// (on a 4 x 2 pixel grid) clear of every label shown. Where there is none (a view too full)
/// it is left out (`shown` false), never drawn over another: the caller says how many were
/// (vectorsLegend). Earlier boxes win: give the most important first.
std::vector<LabelBox> placeLabels(std::vector<LabelBox> boxes, glm::vec2 viewMin, glm::vec2 viewMax,
                                  float gap = 2.0f);

/// The line a view with `leftOut` labels left out shows (empty for none), in `language`.
std::string vectorsLegend(std::size_t leftOut, Language language = Language::English);

/// Where the arrows of `p` fall in view `p.view` of `views` views of a `width` x `height` 3D
/// area, with the scene's camera and lights now; `length` is the arrows' length in world units.
VectorsLayout layoutVectors(const InspectedPoint& p, const Scene& scene, int width, int height,
                            int views, float length);

/// The lighting at each of the point's places with the scene's lights and camera now, and the
/// colour at the picked pixel (clamped; per vertex as the shading combines them).
struct PointLighting {
    std::vector<LightingExplanation> lighting; ///< one per point
    glm::vec3 color{0.0f};
};
PointLighting relight(const InspectedPoint& p, const Scene& scene);

/// Where a world point falls in view `x0`.. of a `w` x `h` view (window pixels, y down), and
/// whether it is in front of the camera.
struct Projected {
    glm::vec2 p;
    bool visible;
};
Projected projectInView(const Scene& scene, const glm::vec3& world, int x0, int w, int h);

} // namespace llum::lab

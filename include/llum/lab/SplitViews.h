#pragma once

// llum_lab: the split view of both front ends (the viewer and the page): which views the 3D
// area shows, what each is labelled, which view a column is in, the heat map of the two sides,
// and the views, their labels and the heat map composed into the one image a screenshot is.
#include "llum/core/Image.h"
#include "llum/core/ImageCompare.h"
#include "llum/core/Messages.h"
#include "llum/core/Scene.h"

#include <glm/vec3.hpp>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace llum::lab {

/// Split view: the same scene in two settings side by side, and optionally the difference.
struct SplitView {
    bool enabled = false;
    Shading left = Shading::Gouraud;
    Shading right = Shading::Phong;
    bool heatMap = false;
    /// Per side: the student's program ("yours") instead of llum's; that side's shading is
    /// then the reference's the other side is compared with (the viewer's; the page has none).
    std::array<bool, 2> yours{};
    /// How many views share the 3D area: 1, 2, or 3 with the heat map.
    int views() const { return enabled ? (heatMap ? 3 : 2) : 1; }
    /// Whether view `v` (0 or 1) is a "yours" side.
    bool isYours(int v) const { return enabled && v >= 0 && v < 2 && yours[std::size_t(v)]; }
    /// The shading view `v` (0 or 1) draws llum's reference with: its side's, `single`
    /// without a split.
    Shading shading(int v, Shading single) const {
        return enabled ? (v == 0 ? left : right) : single;
    }
    /// The shading of the reference a "yours" side `v` is compared with: the other side's
    /// (phong if both are yours).
    Shading referenceShading(int v) const {
        const int other = 1 - v;
        return yours[std::size_t(other)] ? Shading::Phong : other == 0 ? left : right;
    }
    /// The view that column `x` of an area of views `viewWidth` wide is in (0 without a split;
    /// 2: the heat map), `x` made relative to it.
    int viewAt(int& x, int viewWidth) const;
};

/// What a "yours" side's label and its neighbour's say: the student's pair ("a.vert +
/// b.frag"), the variable watched, and the stage llum check read in the program.
struct YoursLabel {
    std::string shaderNames, watch, stage;
};

/// What view `view` shows, as its label says it: "0: gouraud, vertex normals, phong R.v"
/// (2: "2: difference |left - right|"; a yours side: "1: yours, a.vert + b.frag"; a reference
/// beside a yours side with a stage known: " (your stage)" or " (yours is per-vertex)").
/// The words are `language`'s (llum/core/Messages.h).
std::string viewLabel(const SplitView& split, const Scene& scene, int view,
                      const YoursLabel& yours = {}, Language language = Language::English);
/// Every view's label, one a line.
std::string viewLabels(const SplitView& split, const Scene& scene, const YoursLabel& yours = {},
                       Language language = Language::English);

/// Where each split view's label goes (its box's top-left corner, in the view), and its
/// BitmapFont scale: 1 in views narrower than 480 pixels, else 2.
inline constexpr int LABEL_X = 4, LABEL_Y = 24, LABEL_PAD = 2;
inline int labelScale(int viewWidth) {
    return viewWidth < 480 ? 1 : 2;
}

/// The heat map view of the two sides: compareImages' heat map (threshold 0) with its legend
/// over the bottom HEAT_MAP_LEGEND_HEIGHT rows where the view is that high (as `llum compare
/// --diff` draws it: one scale), and the largest channel difference.
struct HeatMapView {
    Image image;
    int maxDiff = 0;
};
HeatMapView heatMapView(const Image& left, const Image& right);

/// The 3D area as one image, `width` x `height`: the background, then view v's image at
/// column v * viewWidth (clipped), then, with two views or more, each label of `labels`
/// (one per view; empty: none) in a black box of white BitmapFont text at (LABEL_X, LABEL_Y)
/// of its view, clipped to the view.
Image composeViews(const std::vector<const Image*>& views, int viewWidth, int width, int height,
                   const glm::vec3& background, const std::vector<std::string>& labels = {});

/// A view of `width` x `height` filled with the background (a side with nothing to show).
Image backgroundImage(int width, int height, const glm::vec3& background);

/// A front end's picture of the scene: drawn once by `draw` (a renderer of one view), or in a
/// split each side drawn with its shading (the scene's shading changed for the draw and then
/// restored, also when `draw` throws) and composed with the heat map; heatMax is the heat
/// map's largest difference, -1 without one. Throws what `draw` throws.
struct SplitPicture {
    Image image;
    int heatMax = -1;
};
SplitPicture drawSplit(Scene& scene, const SplitView& split,
                       const std::function<Image(const Scene&)>& draw);

} // namespace llum::lab

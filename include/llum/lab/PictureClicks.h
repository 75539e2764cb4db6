#pragma once

// llum_lab: what a click on a front end's picture explains (the page's; the viewer's inspector
// is Session::inspect): `llum explain`'s text for the view the pixel is in, and the explain
// arrows there as the viewer draws them.
#include "llum/core/Image.h"
#include "llum/core/RenderOptions.h"
#include "llum/core/Scene.h"
#include "llum/lab/SplitViews.h"

#include <string>
#include <vector>

namespace llum::lab {

/// The explain arrows' length in world units: 5 normals' lengths (sceneScale: 1.5% of the
/// scene's size each), 7.5% of the scene.
float vectorLength(const Scene& scene);

/// The scene as view `view` of the split draws it (a side with its shading).
Scene viewScene(const Scene& scene, const SplitView& split, int view);

/// `llum explain`'s text for pixel (x, y) of the picture (row 0 at the top): of the scene when
/// it is not split; in a split, of the view x falls in, after "view V, pixel (X, Y):" in that
/// view's pixels; on the heat map, the largest channel difference of the two sides there, read
/// from `picture`. An error is the text.
std::string explainPicture(const Scene& scene, const SplitView& split, const Image& picture, int x,
                           int y, const RenderOptions& options);

/// The explain arrows at pixel (x, y) of the picture (N, v, L_i, R_i or H_i), as the viewer
/// lays them out: six numbers each, kind (0 N, 1 v, 2 L, 3 R or H), light (-1 for N and v),
/// then from x, y and to x, y in the picture's pixels; per vertex for flat and gouraud. Empty
/// for the background, the heat map and an error.
std::vector<float> pictureVectors(const Scene& scene, const SplitView& split, int x, int y,
                                  const RenderOptions& options);

} // namespace llum::lab

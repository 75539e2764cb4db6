#pragma once

// The page's state and what its controls do, in C++ (Bindings.cpp hands it to JS; Lab.cpp, and
// LabViews.cpp for the split view and the explain vectors): one scene,
// rendered by llum's GlRenderer on WebGL2 (as `llum render` does on the GPU) or by the CPU
// reference renderer, exactly as `llum render --backend cpu` does.

#include "llum/core/Image.h"
#include "llum/core/RenderOptions.h"
#include "llum/core/Scene.h"
#include "llum/lab/SplitViews.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace llum::web {

class WebGlRenderer;

class Lab {
  public:
    Lab(); ///< the default scene, drawn with the CPU reference until setRenderer("gpu")
    ~Lab();

    /// The scenes the page lists, comma-separated: the default scene, docs/scenes' files,
    /// the lecture's square, glmark2's bunny, and the lecture's figures' scenes
    /// (docs/scenes/lecture, `llum figures`' scene files) as lecture/NAME.
    static std::string sceneNames();

    // Each of these returns "" or the error's message; on an error the scene is unchanged.
    std::string loadNamed(const std::string& name);
    /// A scene file (.json) or a model (OBJ, PLY, OFF, STL) in the module's file system, read as
    /// `llum render PATH` reads it: messages name `path` as given.
    std::string loadFile(const std::string& path);
    std::string setShading(const std::string& mode);
    /// face or vertex, for every object: what `--normals` does.
    std::string setNormals(const std::string& mode);
    std::string setSize(int width, int height);
    /// uniform, area or angle, for every object: the scene file's "weighting" (SPEC §3), how
    /// `--normals vertex` sums the face normals around a vertex.
    std::string setWeighting(const std::string& mode);
    std::string weighting() const; ///< the first object's
    /// The subdivisions of every object whose primitive takes them (quad, icosphere): the scene
    /// file's "subdivisions", the viewer's `subdivisions N`, in the primitive's range.
    std::string setSubdivisions(int n);
    int subdivisions() const; ///< the first such object's, -1 when none takes them
    /// phong (R.v) or blinn (N.H): the scene file's "specular".
    std::string setSpecular(const std::string& model);
    std::string specular() const;

    int lightCount() const { return int(scene_.lights.size()); }
    std::vector<float> lightPosition(int light) const;
    std::string setLightPosition(int light, float x, float y, float z);
    std::vector<float> lightColor(int light) const; ///< If, rgb
    std::string setLightColor(int light, float r, float g, float b);
    /// world or eye: the scene file's light "space" (the same numbers read in SCA or SCO).
    std::string lightSpace(int light) const;
    std::string setLightSpace(int light, const std::string& space);
    /// Moves the light by a drag on the picture from (x0, y0) to (x1, y1) (image pixels, row 0
    /// at the top; in a split, of the view it starts in): in the plane through the light
    /// parallel to the screen, so that it stays under the pointer at its depth.
    std::string dragLight(int light, float x0, float y0, float x1, float y1);

    /// The split view, as `llum view`'s: the scene drawn with `left` and `right` shadings side
    /// by side, and with `heat` the difference heat map (compareImages, its legend over the
    /// bottom rows, as the viewer draws it) as a third view. Each view is the scene's size.
    std::string setSplit(bool on, const std::string& left, const std::string& right, bool heat);
    bool split() const { return split_.enabled; }
    /// The viewer's labels of the views, one a line ("0: phong, vertex normals, phong R.v"),
    /// in `language` ("en", "ca" or "es"; English for any other).
    std::string viewLabels(const std::string& language) const;
    /// The heat map's largest difference (0..255), -1 without one.
    int heatMapMax() const { return heatMax_; }
    int objectCount() const { return int(scene_.objects.size()); }
    /// An object's material: ka rgb, kd rgb, ks rgb, n (10 values; none for no such object).
    std::vector<float> material(int object) const;
    std::string setMaterial(int object, const std::vector<float>& values);

    /// "gpu": llum's GlRenderer on a WebGL2 context of the canvas #gl-canvas (made on the
    /// first call); "cpu": the CPU reference. Returns "" or why not (no WebGL2: the renderer
    /// stays the CPU one).
    std::string setRenderer(const std::string& name);
    /// The WebGL2 context was lost (the page's webglcontextlost): the GPU renderer is dropped
    /// and the CPU reference draws; a later setRenderer("gpu") makes a new context.
    void loseGpu();
    /// "gpu" or "cpu": the renderer asked for (the one that drew is lastRenderer()).
    std::string renderer() const { return gpu_ && useGpu_ ? "gpu" : "cpu"; }
    /// The renderer of the last frame: "cpu" also when the GPU was asked for a scene that
    /// WebGL2 cannot draw (renderNote() says why).
    const std::string& lastRenderer() const { return lastRenderer_; }
    /// "" or why the last frame was drawn by the CPU reference instead of the GPU.
    const std::string& renderNote() const { return renderNote_; }
    /// The WebGL2 context's GL_RENDERER and GL_VERSION ("" before setRenderer("gpu")).
    std::string deviceName() const;

    /// Renders the scene; returns the milliseconds it took, or -1 and keeps the last image
    /// when it failed (renderError says why: the page's memory, most likely).
    double render();
    const std::string& renderError() const { return renderError_; }
    /// The scene as it is (the student's pair draws it: StudentPair.h).
    const Scene& scene() const { return scene_; }
    /// The scene drawn with `shading` by the renderer render() uses (the GPU's, or the CPU
    /// reference): the reference beside the student's pair. Throws what the renderer throws.
    Image renderShaded(Shading shading);
    const Image& image() const { return image_; }
    /// The size of one view (the scene's image): a split view's picture is two or three wide.
    int viewWidth() const { return scene_.image.width; }
    int viewHeight() const { return scene_.image.height; }
    /// `llum explain --pixel x,y --no-gpu`'s text for the last scene rendered.
    std::string explain(int x, int y) const;
    /// The explain vectors at pixel (x, y), as the viewer draws them (N, v, L_i, R_i or H_i):
    /// six numbers each, kind (0 N, 1 v, 2 L, 3 R or H), light, then from x, y and to x, y in
    /// the picture's pixels; per vertex for flat and gouraud. Empty for the background.
    std::vector<float> vectors(int x, int y) const;
    /// The scene as a scene file (SceneWriter): what the page shows and the tests render natively.
    std::string sceneJson() const;
    std::string shading() const;
    /// The first object's normals: face or vertex (a model's own count as vertex); "" without
    /// objects.
    std::string normals() const;
    std::string notes() const;

  private:
    Scene scene_;
    Image image_;
    std::string renderError_;
    std::unique_ptr<WebGlRenderer> gpu_; ///< made by the first setRenderer("gpu")
    bool useGpu_ = false;
    bool meshesChanged_ = true; ///< the GPU's copy of the meshes is out of date
    std::string lastRenderer_ = "cpu";
    std::string renderNote_;
    lab::SplitView split_; ///< no "yours" sides on the page
    int heatMax_ = -1;

    static RenderOptions pageOptions();
    Image renderOne(const Scene& scene);
};

} // namespace llum::web

#pragma once

// The page's lab, in C++ (Bindings.cpp hands it to JS): llum_lab's Session, changed by the
// page's controls as lines of the viewer's command language (lab::runLines) and llum_lab's
// edits, rendered by llum's GlRenderer on WebGL2 (as `llum render` does on the GPU) or by the
// CPU reference renderer, exactly as `llum render --backend cpu` does.

#include "llum/core/Image.h"
#include "llum/core/RenderOptions.h"
#include "llum/core/Scene.h"
#include "llum/lab/Session.h"

#include <memory>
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
    /// Lines of the viewer's command language (docs/viewer.md: `shading phong`, `light 0 space
    /// eye`, `split flat phong`, ...), all or none: lab::runLines.
    std::string run(const std::string& lines);
    /// What the controls show, as JSON (lab::controlsJson).
    std::string controls() const;
    /// The URL's ?shading=MODE, read as the command line's --shading reads it.
    std::string setShading(const std::string& mode);
    std::string setSize(int width, int height);
    /// For every object, as `--normals`, the scene file's "weighting" and "subdivisions" do:
    /// face or vertex normals; uniform, area or angle; a quad's or icosphere's subdivisions.
    std::string setNormals(const std::string& mode);
    std::string setWeighting(const std::string& mode);
    std::string setSubdivisions(int n);
    /// A light's position as the sliders move it (a directional light stays one).
    std::string setLightPosition(int light, float x, float y, float z);
    /// lab::dragLight: the light stays under the pointer at its depth.
    std::string dragLight(int light, float x0, float y0, float x1, float y1);
    /// The viewer's labels of the split's views, one a line, in `language` (ca, es or en).
    std::string viewLabels(const std::string& language) const;
    /// The heat map's largest difference (0..255), -1 without one.
    int heatMapMax() const { return heatMax_; }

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
    const Scene& scene() const { return lab_.scene; }
    /// The scene drawn with `shading` by the renderer render() uses (the GPU's, or the CPU
    /// reference): the reference beside the student's pair. Throws what the renderer throws.
    Image renderShaded(Shading shading);
    const Image& image() const { return image_; }
    /// `llum explain --pixel x,y --no-gpu`'s text, and the explain vectors (lab::pictureVectors),
    /// at pixel (x, y) of the last picture.
    std::string explain(int x, int y) const;
    std::vector<float> vectors(int x, int y) const;
    /// The scene as a scene file (SceneWriter): what the page shows and the tests render natively.
    std::string sceneJson() const;
    std::string notes() const;

  private:
    lab::Session lab_;
    Image image_;
    std::string renderError_;
    std::unique_ptr<WebGlRenderer> gpu_; ///< made by the first setRenderer("gpu")
    bool useGpu_ = false;
    std::string lastRenderer_ = "cpu";
    std::string renderNote_;
    int heatMax_ = -1;
    bool upload_ = true; ///< the GPU's copy of the meshes is out of date

    void settle();
    Image renderOne(const Scene& scene);
    template <class F> std::string everyObject(F&& edit);
};

} // namespace llum::web

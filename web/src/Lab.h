#pragma once

// The page's state and what its controls do, in C++ (Bindings.cpp hands it to JS): one scene,
// rendered by llum's GlRenderer on WebGL2 (as `llum render` does on the GPU) or by the CPU
// reference renderer, exactly as `llum render --backend cpu` does.

#include "llum/Image.h"
#include "llum/Scene.h"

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
    /// the lecture's square and glmark2's bunny.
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

    int lightCount() const { return int(scene_.lights.size()); }
    std::vector<float> lightPosition(int light) const;
    void setLightPosition(int light, float x, float y, float z);
    /// The first object's material: ka rgb, kd rgb, ks rgb, n (10 values).
    std::vector<float> material() const;
    void setMaterial(const std::vector<float>& values);

    /// "gpu": llum's GlRenderer on a WebGL2 context of the canvas #gl-canvas (made on the
    /// first call); "cpu": the CPU reference. Returns "" or why not (no WebGL2: the renderer
    /// stays the CPU one).
    std::string setRenderer(const std::string& name);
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
    const Image& image() const { return image_; }
    /// `llum explain --pixel x,y --no-gpu`'s text for the last scene rendered.
    std::string explain(int x, int y) const;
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
};

} // namespace llum::web

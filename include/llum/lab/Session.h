#pragma once

// llum_lab: the lab's state as a front end shows it (the viewer's window; the script and the
// keys change it as the panel and the mouse do), GL-free: what the window draws is decided here
// and drawn by the window.
#include "llum/core/Image.h"
#include "llum/core/Messages.h"
#include "llum/core/Scene.h"
#include "llum/lab/InspectedPoint.h"
#include "llum/lab/SplitViews.h"
#include "llum/soft/Explain.h"

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace llum::lab {

/// What the viewer draws over the lit image (the GPU renderer's OverlayOptions carries them).
struct Overlays {
    bool wireframe = false;
    bool vertexNormals = false;
    bool faceNormals = false;
    bool lightMarkers = false;
    /// Each object's normals are drawn at its own length times this.
    float normalScale = 1.0f;
};

/// Everything the window shows, changed by the panel, the keys, the mouse and the script.
/// The scene is the one `llum render` would render (after Save).
struct Session {
    Scene scene;
    Camera home; ///< what R goes back to
    std::filesystem::path source;
    int selectedObject = 0;
    int selectedLight = 0;
    Overlays overlays;
    SplitView split;
    bool help = false;
    Language language = Language::English; ///< the panel's, labels' and status lines' (--lang)
    std::optional<glm::ivec2> inspected;   ///< the pixel last clicked, in its view
    int inspectedView = 0;                 ///< which view of a split it is in
    std::string inspection;                ///< `llum explain`'s text for that pixel
    std::optional<InspectedPoint> point;   ///< its point, whose vectors the view draws
    std::string status;                    ///< the last message shown in the panel
    std::string shaderNames;               ///< "a.vert + b.frag": the student's pair, if any
    std::array<Image, 2> yoursImages;      ///< what a "yours" side drew last, per side
    /// What the inspection depends on (inspectionKey) when it was computed, its 3D area's
    /// size, and how many inspections there were so far (a new one is a new trace to run).
    std::string inspectedKey;
    glm::ivec2 inspectedArea{0};
    int inspections = 0;
    /// The trace of the inspected pixel of a "yours" view (the student's source with its
    /// values, StudentTools), or the line that says why there is none; empty elsewhere.
    std::string trace;
    bool tracing = false; ///< a trace of the inspected pixel is running
    /// Set by YoursSide once a frame: the student's program drawing now (its generation, 0
    /// for none), the stage llum check read in it ("per-vertex", "per-fragment" or empty
    /// until the check of that version is done), and the light it fixes, which the reference
    /// sides are lit by.
    int yoursGeneration = 0;
    std::string yoursStage;
    std::optional<Light> referenceLight;
    /// `watch NAME[@LINE]`: the yours view shows that variable (empty: the program's image).
    std::string watch;

    enum Dirty : std::uint8_t { REBUILD = 1, MATERIAL = 2 };
    std::vector<std::uint8_t> dirty; ///< per object: what must be redone before drawing
    bool reuploadAll = true;

    /// Replaces the scene (a file opened); everything is re-uploaded.
    void setScene(Scene s, std::filesystem::path from);
    /// The selected object, if there is one.
    Object* object();
    Light* light();

    /// Marks object i for buildObject (geometry or normals changed) or a material update.
    void markRebuild(std::size_t i);
    void markMaterial(std::size_t i);

    /// Adds a white point light at the eye, in world space, and selects it; throws
    /// UsageError when there are MAX_LIGHTS already (lab::edit::addLight).
    void addLight();
    void removeLight(int i); ///< throws UsageError for no such light
    /// lab::edit::attach: the light stays where it is, in the other space.
    void attachLight(std::size_t i, bool attached);

    /// Sets material (ka, kd, ks, n) of object i: the override the scene file would carry.
    void setMaterial(std::size_t i, const Material& m);

    /// The pixel inspector: explains pixel (x, y) (row 0 at the top) of view `view` (0 or 1;
    /// 2 is the heat map) of a 3D area `width` x `height`, as `llum explain` does with the
    /// CPU pipeline, and keeps the text in `inspection`. Returns the explanation. On a "yours"
    /// side the reference is the other side's shading (phong if both are yours), and the text
    /// starts with the student's colour there, the reference's and their difference.
    PixelExplanation inspect(int x, int y, int view, int width, int height);
    /// Everything an inspection depends on, as one string: the scene's settings (shading,
    /// lights, materials, camera, normals: its scene file), the split, the 3D area's size, the
    /// student's program and the light it fixes.
    std::string inspectionKey(int width, int height) const;
    /// Inspects the inspected pixel again when what it depends on changed since (a script's
    /// line, the panel, the mouse); true when it did.
    bool refreshInspection(int width, int height);
    /// Whether the inspected view is a "yours" side (its trace is the student's program's).
    bool inspectedYours() const;
    /// What view `view` of the split shows, as its label says it (lab::viewLabel; views
    /// numbered as the script's `inspect` numbers them; 2 is the heat map).
    std::string viewLabel(int view) const;

    /// Once llum check has read the student's program's stage (yoursStage): with one side
    /// "yours" and the other llum's, that side follows it (per-vertex: gouraud, per-fragment:
    /// phong). Returns the shading when the side changed to it.
    std::optional<Shading> followStage();

    std::size_t triangles() const;
    /// A length for normals lines: 1.5% of the scene's size.
    float sceneScale() const;
};

} // namespace llum::lab

#include "llum/lecture/Figures.h"

#include "llum/io/Apng.h"
#include "llum/lecture/Experiments.h"
#include "llum/lecture/Gallery.h"
#include "llum/lecture/LectureScenes.h"
#include "llum/lecture/Plot.h"

#include "llum/core/ImageCompare.h"
#include "llum/io/AtomicFile.h"
#include "llum/io/Png.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace llum::lecture {

namespace fs = std::filesystem;

namespace {

std::string fixed(double v, int digits = 2) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

// Panels without a title (the page's heading names the figure, with its accents), labels at
// the gallery's scale.
Composite compose(const Gallery& g, const std::vector<Panel>& panels, int columns = 0) {
    return composePanels(panels, "", columns, g.labelScale());
}

// Where an object-space point of the scene's first object lands: pixel (x, y), row 0 at the
// top, and its NDC depth.
glm::vec3 windowOf(const Scene& s, glm::vec3 p) {
    const glm::vec4 clip = s.camera.proj(float(s.image.width) / float(s.image.height)) *
                           s.camera.view() * s.objects[0].transform * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * float(s.image.width),
            (0.5f - ndc.y * 0.5f) * float(s.image.height), ndc.z};
}

// Marks, inside each front-facing triangle of the first object, the corner whose colour flat
// shading spreads over it (the provoking vertex: OpenGL's last by default): a dot a third of
// the way from that corner to the triangle's centre.
Image markProvokingVertices(Image image, const Scene& s) {
    const Mesh& m = s.objects[0].mesh;
    const int dot = std::max(1, s.image.width / 160);
    for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::vec3 p[3] = {m.positions[m.indices[t]], m.positions[m.indices[t + 1]],
                                m.positions[m.indices[t + 2]]};
        const glm::vec3 w[3] = {windowOf(s, p[0]), windowOf(s, p[1]), windowOf(s, p[2])};
        // Counter-clockwise in GL's window space is clockwise with y down.
        const float area =
            (w[1].x - w[0].x) * (w[2].y - w[0].y) - (w[2].x - w[0].x) * (w[1].y - w[0].y);
        if (area > -float(8 * dot * dot)) // back-facing, or too small to mark
            continue;
        const int pv = s.provokingVertex == ProvokingVertex::Last ? 2 : 0;
        const glm::vec3 centre = (w[0] + w[1] + w[2]) / 3.0f;
        const glm::vec3 at = w[pv] + 0.35f * (centre - w[pv]);
        fillRect(image, int(at.x) - dot, int(at.y) - dot, 2 * dot + 1, 2 * dot + 1,
                 {40, 230, 255, 255});
    }
    return image;
}

void modelTerms(Gallery& g) {
    const int n = g.panelSize();
    Scene ambient = objectScene("teapot", Shading::Phong, NormalsMode::Vertex, n);
    ambient.lights.clear();
    Scene diffuse = objectScene("teapot", Shading::Phong, NormalsMode::Vertex, n);
    diffuse.objects[0].mesh.specular.assign(diffuse.objects[0].mesh.vertexCount(), glm::vec3(0));
    diffuse.objects[0].spec.material->specular = glm::vec3(0.0f);
    const Scene full = objectScene("teapot", Shading::Phong, NormalsMode::Vertex, n);
    Figure f;
    f.name = "model-terms";
    f.lecture = "Recordem: càlcul color en un punt";
    f.captionEn = "The empirical model term by term, per fragment (Phong shading, smoothed "
                  "vertex normals) on the teapot: the ambient "
                  "term Ia ka alone (no lights), plus Lambert's diffuse If kd cos(phi), plus "
                  "Phong's specular If ks cos^n(alpha).";
    f.captionCa = "El model empíric terme a terme, per fragment (Phong, normals per vèrtex), a "
                  "la tetera: només el terme "
                  "ambient Ia ka (sense focus), més el difús de Lambert, més l'especular de "
                  "Phong.";
    f.composite = compose(g, {{g.render(ambient, "model-terms-ambient"), "ambient"},
                              {g.render(diffuse, "model-terms-diffuse"), "+ diffuse"},
                              {g.render(full, "model-terms-specular"), "+ specular"}});
    g.add(std::move(f));
}

void whereComputed(Gallery& g) {
    const int n = g.panelSize();
    Figure f;
    f.name = "vs-vs-fs";
    f.lecture = "Procés de visualització: on es calcula el color?";
    f.captionEn = "Where the colour is computed, on the same coarse sphere (16 x 8, smoothed "
                  "vertex normals): in the "
                  "vertex shader, then interpolated (Gouraud), or in the fragment shader from "
                  "the interpolated N and V (Phong shading).";
    f.captionCa = "On es calcula el color, a la mateixa esfera (normals per vèrtex): al vertex "
                  "shader i "
                  "interpolat (Gouraud) o al fragment shader amb N i V interpolades (Phong).";
    f.composite = compose(
        g,
        {{g.render(objectScene("sphere", Shading::Gouraud, NormalsMode::Vertex, n),
                   "vs-vs-fs-gouraud"),
          "colour in the VS"},
         {g.render(objectScene("sphere", Shading::Phong, NormalsMode::Vertex, n), "vs-vs-fs-phong"),
          "colour in the FS"}});
    g.add(std::move(f));
}

void flatGouraud(Gallery& g) {
    const int n = g.panelSize();
    // The same sphere, with its smoothed vertex normals, in both panels: only the mode
    // changes. Flat lights each triangle with its face normal whatever the mesh carries.
    // The lecture's faceted flat on the smoothed sphere: each triangle lit with its face
    // normal ("flat_normal": "face"; the default lights it with its provoking vertex's own).
    Scene flat = objectScene("sphere", Shading::Flat, NormalsMode::Vertex, n);
    flat.flatNormal = FlatNormal::Face;
    const Scene gouraud = objectScene("sphere", Shading::Gouraud, NormalsMode::Vertex, n);
    Figure f;
    f.name = "flat-gouraud";
    f.lecture = "Shading de polígons: flat vs Gouraud/smooth";
    f.captionEn = "The same sphere (16 x 8, smoothed vertex normals) in two modes. Left, the "
                  "lecture's flat shading: each face lit once, with its face normal "
                  "(\"flat_normal\": \"face\"), at its provoking vertex, and filled with that "
                  "one colour: the sphere looks faceted. Right, Gouraud shading with the vertex "
                  "normals: each vertex lit "
                  "with its own normal, the three colours interpolated: the facets are gone "
                  "inside, the silhouette stays polygonal.";
    f.captionCa = "La mateixa esfera (normals per vèrtex) en dos modes. Esquerra, el colorat "
                  "constant (flat) de la classe: cada cara il·luminada un cop amb la seva "
                  "normal de cara (\"flat_normal\": \"face\"), un color per cara. Dreta, Gouraud "
                  "amb les normals per "
                  "vèrtex: colors dels vèrtexs interpolats.";
    f.composite = compose(g, {{g.render(flat, "flat-gouraud-flat"), "flat\n(face N)"},
                              {g.render(gouraud, "flat-gouraud-gouraud"), "Gouraud\nvertex N"}});
    f.data = {{"shading", {"flat", "gouraud"}}, {"normals", "vertex"}};
    g.add(std::move(f));
}

// What a plain `flat` varying does with smoothed normals, apart from the lecture's flat: each
// triangle shows the colour lit with its provoking vertex's own normal.
void provokingVertex(Gallery& g) {
    const int n = g.panelSize();
    Scene last = objectScene("sphere", Shading::Flat, NormalsMode::Vertex, n);
    last.flatNormal = FlatNormal::Provoking;
    Scene first = last;
    first.provokingVertex = ProvokingVertex::First;
    Figure f;
    f.name = "provoking-vertex";
    f.lecture = "Flat shading i el vèrtex provocador";
    f.captionEn = "Flat shading as OpenGL does it, llum's default: what a shader that only "
                  "marks its colour `flat` shows on smoothed vertex normals. Each triangle gets "
                  "the colour lit at its provoking vertex "
                  "with that vertex's own normal: OpenGL's default, the last vertex (left), or "
                  "the first (right); a dot near each triangle's provoking corner marks it. The "
                  "two triangles of a quad take their colours from corners on different rows "
                  "of the sphere, so the quads show two colours, in stripes, and the stripes "
                  "move with the provoking vertex.";
    f.captionCa =
        "El flat d'OpenGL, el de llum per defecte: un shader que només declara el "
        "color `flat`, amb normals per vèrtex. Cada triangle pren el color del seu vèrtex "
        "provocador (el darrer, esquerra; el primer, dreta; marcat amb un punt), "
        "calculat amb la normal d'aquell vèrtex: franges.";
    f.composite =
        compose(g, {{markProvokingVertices(g.render(last, "provoking-vertex-last"), last),
                     "flat, vertex N\nprovoking: last"},
                    {markProvokingVertices(g.render(first, "provoking-vertex-first"), first),
                     "flat, vertex N\nprovoking: first"}});
    f.data = {{"shading", "flat"}, {"normals", "vertex"}, {"flat_normal", "provoking"}};
    g.add(std::move(f));
}

void vsLimitation(Gallery& g) {
    const int n = g.panelSize();
    Figure f;
    f.name = "vs-limitation";
    f.lecture = "Càlcul color en VS: limitacions";
    f.captionEn = "A large square (two triangles) under a light " + fixed(LIMIT_HEIGHT) +
                  " above its centre, its vertex normals all its face's: how it should look "
                  "(lit per fragment, Phong shading) and how it looks (lit at its four corners, "
                  "in the VS, then interpolated: Gouraud shading): the highlight and the bright "
                  "centre are lost.";
    f.captionCa = "Un quadrat gran (normals per vèrtex, les de la cara) sota un focus proper: com "
                  "s'hauria de veure (per fragment, Phong) i com es veu (calculat als quatre "
                  "vèrtexs, al VS: Gouraud).";
    f.composite = compose(
        g,
        {{g.render(squareUnderLight(LIMIT_HEIGHT, Shading::Phong, 1, n), "vs-limitation-phong"),
          "how it should look"},
         {g.render(squareUnderLight(LIMIT_HEIGHT, Shading::Gouraud, 1, n), "vs-limitation-gouraud"),
          "how it looks"}});
    g.add(std::move(f));

    // The light approaching: a strip (FS above, VS below) and an animation.
    std::vector<Panel> fs, vs;
    for (float h : APPROACH_HEIGHTS) {
        const std::string tag = fixed(h);
        fs.push_back(
            {g.render(squareUnderLight(h, Shading::Phong, 1, n / 2), "light-approach-phong-" + tag),
             "FS h=" + tag});
        vs.push_back({g.render(squareUnderLight(h, Shading::Gouraud, 1, n / 2),
                               "light-approach-gouraud-" + tag),
                      "VS h=" + tag});
    }
    std::vector<Panel> strip = fs;
    strip.insert(strip.end(), vs.begin(), vs.end());
    Figure a;
    a.name = "light-approach";
    a.lecture = "Què passa si apropem el focus de llum al quadrat?";
    a.captionEn = "The light approaches the square (height above its centre, left to right; "
                  "its vertex normals all its face's). Per fragment (Phong shading, top) the "
                  "point under the light keeps its full diffuse light "
                  "(N.L = 1) and the highlight narrows; per vertex (Gouraud shading, bottom) "
                  "the corners see the "
                  "light at a growing angle phi, so the whole square darkens. "
                  "light-approach-anim.png is the same as an animation "
                  "(APNG).";
    a.captionCa = "El focus s'apropa al quadrat (normals per vèrtex): per fragment (Phong) el punt "
                  "sota el focus manté tota la llum difusa i la taca especular s'estreny; per "
                  "vèrtex (Gouraud) l'angle phi als vèrtexs "
                  "creix i tot el quadrat s'enfosqueix.";
    a.composite = composePanels(strip, "", int(fs.size()), g.labelScale());
    std::vector<Image> frames;
    for (int i = 0; i <= 16; ++i) {
        const float h = 2.0f * std::pow(0.05f / 2.0f, i / 16.0f); // 2 down to 0.05
        Image p = g.renderer().render(squareUnderLight(h, Shading::Phong, 1, n / 2));
        Image v = g.renderer().render(squareUnderLight(h, Shading::Gouraud, 1, n / 2));
        frames.push_back(
            composePanels({{p, "FS"}, {v, "VS"}}, "light at h=" + fixed(h), 0, g.labelScale())
                .image);
    }
    writeApng(frames, g.folder() / "light-approach-anim.png", 300);
    a.extras.push_back("light-approach-anim.png");
    g.add(std::move(a));
}

void subdivisions(Gallery& g) {
    const int n = g.panelSize();
    const float h = SUBDIVISION_LIGHT[2];
    const glm::vec2 offset(SUBDIVISION_LIGHT[0], SUBDIVISION_LIGHT[1]);
    const Image reference =
        g.render(squareUnderLight(h, Shading::Phong, 1, n, offset), "subdivisions-phong");
    std::vector<Panel> panels;
    Series error{"VS vs FS", {}, {0.85f, 0.35f, 0.1f}};
    nlohmann::ordered_json data = nlohmann::ordered_json::array();
    for (int s : SUBDIVISIONS) {
        const Image im = g.render(squareUnderLight(h, Shading::Gouraud, s, n, offset),
                                  "subdivisions-" + std::to_string(s));
        const double e = compareImages(im, reference, 0).meanDiff;
        error.points.push_back({double(s), e});
        data.push_back({{"subdivisions", s}, {"mean_abs_error", e}});
        panels.push_back(
            {im, "VS " + std::to_string(s) + "x" + std::to_string(s) + "\nerror " + fixed(e, 1)});
    }
    panels.push_back({reference, "FS\n(reference)"});
    Figure f;
    f.name = "subdivisions";
    f.lecture = "Possible solució: discretitzar més";
    f.captionEn = "The square split into 1, 2, 4, 8, 16 and 32 cells per side (its vertex "
                  "normals all its face's), lit per vertex (Gouraud shading), next to the "
                  "per-fragment (Phong) result, under a light 0.5 above the point (0.3, 0.2): "
                  "the more vertices, the closer per-vertex lighting gets. Under each panel, and "
                  "plotted in subdivisions-error.svg: the mean absolute difference (0-255 per "
                  "channel) to the per-fragment image.";
    f.captionCa = "Discretitzar més: el quadrat en 1 a 32 cel·les per costat (normals per "
                  "vèrtex), il·luminat per vèrtex (Gouraud), al costat del resultat per fragment "
                  "(Phong); l'error cau com més vèrtexs.";
    f.composite = compose(g, panels, 4);
    Plot plot;
    plot.title = "Per-vertex error against per-fragment";
    plot.xLabel = "subdivisions per side";
    plot.yLabel = "mean |diff| (0-255)";
    plot.logX = true;
    plot.series.push_back(error);
    writeFileAtomically(g.folder() / "subdivisions-error.svg", plot.svg());
    f.extras = {"subdivisions-error.svg"};
    f.data = data;
    g.add(std::move(f));
}

void normals(Gallery& g) {
    const int n = g.panelSize();
    std::vector<Panel> panels;
    std::vector<std::string> models = {"sphere", "teapot"};
    const fs::path model = realModel();
    const bool haveBunny = fs::exists(model);
    if (haveBunny)
        models.push_back(model.string());
    for (const std::string& m : models) {
        const std::string tag = fs::path(m).stem().string();
        const bool real = m == model.string();
        for (NormalsMode mode : {NormalsMode::Face, NormalsMode::Vertex}) {
            // Lit per fragment in every panel: the normals are the only difference.
            Scene s = objectScene(m, Shading::Phong, mode, n);
            // The real model's 35k faces are smaller than a pixel of the whole model: a
            // close-up (a fifth of the field of view) shows them.
            if (real)
                s.camera.fovy /= REAL_MODEL_ZOOM;
            panels.push_back(
                {g.render(s, "normals-" + tag + (mode == NormalsMode::Face ? "-face" : "-vertex")),
                 tag + (real ? " (close-up)" : "") +
                     (mode == NormalsMode::Face ? "\nface N" : "\nvertex N")});
        }
    }
    Figure f;
    f.name = "normals";
    f.lecture = "Suavitzat d'arestes: normal per cara vs normal per vèrtex";
    f.captionEn = "Face normals against smoothed vertex normals (the normalised sum of the "
                  "adjacent faces' normals), all lit per fragment (Phong shading) so that the "
                  "normals are the "
                  "only difference, on a sphere, the teapot and a real model (glmark2's bunny, "
                  "a close-up: its faces are smaller than a pixel of the whole model): the "
                  "edges disappear inside, the silhouettes do not change, since the geometry is "
                  "the same. (Lit per vertex, a coarse sphere also loses its highlight: that is "
                  "Gouraud's limitation, in vs-vs-fs and vs-limitation.)";
    f.captionCa = "Normal per cara contra normal per vèrtex, tot il·luminat per fragment (Phong): "
                  "les "
                  "arestes desapareixen a l'interior, però la silueta no canvia (la geometria "
                  "és la mateixa). El conill, de prop.";
    if (!haveBunny) {
        f.captionEn += " (The real model is left out: " + model.string() +
                       " is missing; apt-get install glmark2-data.)";
        f.captionCa += " (Falta el model real: " + model.string() + ".)";
    }
    f.composite = compose(g, panels, 2);
    f.data = {{"real_model", haveBunny ? model.string() : ""},
              {"shading", "phong"},
              {"real_model_zoom", REAL_MODEL_ZOOM}};
    g.add(std::move(f));
}

void finalExample(Gallery& g) {
    const int n = g.panelSize();
    Figure f;
    f.name = "final";
    f.lecture = "Exemple final: sense il·luminació i il·luminació en el VS versus FS";
    f.captionEn = "The final example, smoothed vertex normals throughout: no lighting (the "
                  "diffuse colour kd), lighting in the vertex shader (Gouraud shading), lighting "
                  "in the fragment shader (Phong shading); the floor's four corners miss the "
                  "close light's highlight per vertex.";
    f.captionCa = "Exemple final, normals per vèrtex: sense il·luminació, il·luminació en el VS "
                  "(Gouraud) i en el FS (Phong).";
    f.composite =
        compose(g, {{g.render(finalScene(Shading::None, n), "final-none"), "no lighting"},
                    {g.render(finalScene(Shading::Gouraud, n), "final-gouraud"), "in the VS"},
                    {g.render(finalScene(Shading::Phong, n), "final-phong"), "in the FS"}});
    g.add(std::move(f));
}

// The lecture's "Conceptes i preguntes", answered: from llum's own code where the answer is
// how it is built, by `llum experiment` where it can be measured.
void closingQuestions(Gallery& g) {
    g.add(Answer{
        "Càlcul del color en el vèrtex shader. Quants VBOs requereix per VAO d'un model? Quina "
        "informació requereix? Cal fer algun càlcul en el fragment shader? La geometria en quin "
        "sistema de coordenades de referència ha d'estar?",
        "llum draws each object from one VAO with six VBOs, as the lecture does: vertex, normal, "
        "matamb, matdiff, matspec and matshin (and an index buffer). The vertex shader needs the "
        "matrices proj, view, TG and the NormalMatrix, the ambient light and each light's "
        "position and colour (uniforms). It takes the vertex and its normal to eye space (SCO), "
        "the light to SCO by view, and lights there; the fragment shader only writes the "
        "interpolated colour.",
        {"vs-vs-fs.png"}});
    g.add(Answer{"Limitacions del càlcul del color en el vèrtex shader.",
                 "A highlight or a bright spot that falls between vertices is lost: the square "
                 "under a close light is lit only at its four corners (vs-limitation.png), it "
                 "darkens as the light comes closer (light-approach.png), and only subdividing "
                 "it brings the spot back (subdivisions.png: the error falls with every "
                 "subdivision).",
                 {"vs-limitation.png"}});
    g.add(Answer{"Suavitzat d'arestes. Quan cal fer-lo? Quina informació requereix? Degut a quin "
                 "procés del procés de visualització es pot realitzar? Requereix algun càlcul "
                 "extra en el vèrtex i/o en el fragment shader?",
                 "Measured by llum experiment smoothing:\n" + smoothing(g.folder()),
                 {"smoothing.png"}});
    g.add(Answer{"Càlcul del color en el fragment shader. Quina informació requereix? Com "
                 "accedeix a aquesta informació?",
                 "The vertex shader passes N and V in SCO and the material as out variables; "
                 "the rasteriser interpolates them across the triangle and the fragment shader "
                 "reads them as in variables, renormalises N and lights with the lights' "
                 "uniforms (shaders/llum.frag, SHADING_PHONG).",
                 {}});
    g.add(Answer{"Perquè el càlcul de la il·luminació d'una escena és més costós si es realitza "
                 "en el FS que en el VS (la fórmula és la mateixa)?",
                 "Measured by llum experiment cost (the short sweep):\n" + cost(g.folder(), false),
                 {"cost.svg"}});
    std::string vsOrFsText =
        "Measured by llum experiment vs-or-fs: a light close above the centre of a big "
        "two-triangle square, the centre pixel against the pixels at its vertices.\n";
    for (Shading mode : {Shading::Gouraud, Shading::Phong}) {
        const VsOrFsResult r = vsOrFs(mode, g.folder());
        vsOrFsText += std::string(toString(mode)) + ":\n" + r.report + "  " + r.answer;
    }
    g.add(Answer{"Quines limitacions en el realisme d'una escena es resolen calculant la "
                 "il·luminació en el FS enlloc del VS? Quin experiment faries per assegurar-te "
                 "executant un programa si calcula la il·luminació en el VS o en FS?",
                 "Lit per fragment, highlights and bright spots between vertices are kept "
                 "(vs-limitation.png). " +
                     vsOrFsText,
                 {"vs-or-fs-gouraud.png", "vs-or-fs-phong.png"}});
}

} // namespace

std::vector<fs::path> writeFigures(const fs::path& folder, int panelSize) {
    Gallery g(folder, panelSize);
    modelTerms(g);
    whereComputed(g);
    flatGouraud(g);
    provokingVertex(g);
    vsLimitation(g);
    subdivisions(g);
    normals(g);
    finalExample(g);
    closingQuestions(g);
    return g.finish();
}

} // namespace llum::lecture

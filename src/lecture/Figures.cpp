#include "llum/lecture/Figures.h"

#include "llum/Apng.h"
#include "llum/lecture/Gallery.h"
#include "llum/lecture/LectureScenes.h"
#include "llum/lecture/Plot.h"

#include "llum/AtomicFile.h"
#include "llum/ImageCompare.h"
#include "llum/Png.h"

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
    f.lecture = "Recordem: calcul color en un punt";
    f.captionEn = "The empirical model term by term, per fragment on the teapot: the ambient "
                  "term Ia ka alone (no lights), plus Lambert's diffuse If kd cos(phi), plus "
                  "Phong's specular If ks cos^n(alpha).";
    f.captionCa = "El model empíric terme a terme, per fragment, a la tetera: només el terme "
                  "ambient Ia ka (sense focus), més el difús de Lambert, més l'especular de "
                  "Phong.";
    f.composite = composePanels({{g.render(ambient, "model-terms-ambient"), "ambient"},
                                 {g.render(diffuse, "model-terms-diffuse"), "+ diffuse"},
                                 {g.render(full, "model-terms-specular"), "+ specular"}},
                                "I = Ia ka + sum If kd cos(phi) + sum If ks cos^n(alpha)");
    g.add(std::move(f));
}

void whereComputed(Gallery& g) {
    const int n = g.panelSize();
    Figure f;
    f.name = "vs-vs-fs";
    f.lecture = "Proces de visualitzacio";
    f.captionEn = "Where the colour is computed, on the same coarse sphere (16 x 8): in the "
                  "vertex shader, then interpolated (Gouraud), or in the fragment shader from "
                  "the interpolated N and V (Phong shading).";
    f.captionCa = "On es calcula el color, a la mateixa esfera: al vertex shader i "
                  "interpolat (Gouraud) o al fragment shader amb N i V interpolades (Phong).";
    f.composite = composePanels(
        {{g.render(objectScene("sphere", Shading::Gouraud, NormalsMode::Vertex, n),
                   "vs-vs-fs-gouraud"),
          "colour in the VS"},
         {g.render(objectScene("sphere", Shading::Phong, NormalsMode::Vertex, n), "vs-vs-fs-phong"),
          "colour in the FS"}},
        "Vertex shader vs fragment shader");
    g.add(std::move(f));
}

void flatGouraud(Gallery& g) {
    const int n = g.panelSize();
    Figure f;
    f.name = "flat-gouraud";
    f.lecture = "Flat versus Gouraud/smooth shading";
    f.captionEn = "Flat shading (one colour per triangle, the one computed at its last vertex) "
                  "against Gouraud/smooth shading (the vertices' colours interpolated), on the "
                  "same sphere with the same vertex normals.";
    f.captionCa = "Colorat constant (un color per triangle, el del seu darrer vèrtex) contra "
                  "colorat de Gouraud (colors dels vèrtexs interpolats).";
    f.composite =
        composePanels({{g.render(objectScene("sphere", Shading::Flat, NormalsMode::Vertex, n),
                                 "flat-gouraud-flat"),
                        "flat"},
                       {g.render(objectScene("sphere", Shading::Gouraud, NormalsMode::Vertex, n),
                                 "flat-gouraud-gouraud"),
                        "Gouraud / smooth"}},
                      "Flat vs Gouraud shading");
    g.add(std::move(f));
}

void vsLimitation(Gallery& g) {
    const int n = g.panelSize();
    Figure f;
    f.name = "vs-limitation";
    f.lecture = "Calcul color en VS: limitacions";
    f.captionEn = "A large square (two triangles) under a light " + fixed(LIMIT_HEIGHT) +
                  " above its centre: how it should look (lit per fragment) and how it looks "
                  "(lit at its four corners, in the VS, then interpolated): the highlight and "
                  "the bright centre are lost.";
    f.captionCa = "Un quadrat gran sota un focus proper: com s'hauria de veure (per fragment) i "
                  "com es veu (calculat als quatre vèrtexs, al VS).";
    f.composite = composePanels(
        {{g.render(squareUnderLight(LIMIT_HEIGHT, Shading::Phong, 1, n), "vs-limitation-phong"),
          "how it should look"},
         {g.render(squareUnderLight(LIMIT_HEIGHT, Shading::Gouraud, 1, n), "vs-limitation-gouraud"),
          "how it looks"}},
        "Per fragment vs per vertex");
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
    a.lecture = "Que passa si apropem el focus de llum al quadrat?";
    a.captionEn = "The light approaches the square (height above its centre, left to right). "
                  "Per fragment (top) the point under the light keeps its full diffuse light "
                  "(N.L = 1) and the highlight narrows; per vertex (bottom) the corners see the "
                  "light at a growing angle phi, so the whole square darkens. "
                  "light-approach-anim.png is the same as an animation "
                  "(APNG).";
    a.captionCa = "El focus s'apropa al quadrat: per fragment el punt sota el focus manté tota la "
                  "llum difusa i la taca especular s'estreny; per vèrtex l'angle phi als vèrtexs "
                  "creix i tot el quadrat s'enfosqueix.";
    a.composite =
        composePanels(strip, "The light approaches: FS (top) vs VS (bottom)", int(fs.size()));
    std::vector<Image> frames;
    for (int i = 0; i <= 16; ++i) {
        const float h = 2.0f * std::pow(0.05f / 2.0f, i / 16.0f); // 2 down to 0.05
        Image p = g.renderer().render(squareUnderLight(h, Shading::Phong, 1, n / 2));
        Image v = g.renderer().render(squareUnderLight(h, Shading::Gouraud, 1, n / 2));
        frames.push_back(composePanels({{p, "FS"}, {v, "VS"}}, "light at h=" + fixed(h)).image);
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
        panels.push_back({im, "VS " + std::to_string(s) + "x" + std::to_string(s)});
    }
    panels.push_back({reference, "FS"});
    Figure f;
    f.name = "subdivisions";
    f.lecture = "Possible solucio: discretitzar mes";
    f.captionEn = "The square split into 1, 2, 4, 8, 16 and 32 cells per side, lit per vertex, "
                  "next to the per-fragment result, under a light 0.5 above the point (0.3, 0.2): "
                  "the more vertices, the closer per-vertex lighting gets. subdivisions-error.svg "
                  "plots the mean absolute difference "
                  "(0-255 per channel) against the per-fragment image.";
    f.captionCa = "Discretitzar més: el quadrat en 1 a 32 cel·les per costat, il·luminat per "
                  "vèrtex, al costat del resultat per fragment; l'error cau com més vèrtexs.";
    f.composite = composePanels(panels, "Discretitzar mes: subdivisions under per-vertex light", 4);
    Plot plot;
    plot.title = "Per-vertex error against per-fragment";
    plot.xLabel = "subdivisions per side";
    plot.yLabel = "mean |diff| (0-255)";
    plot.logX = true;
    plot.series.push_back(error);
    writeFileAtomically(g.folder() / "subdivisions-error.svg", plot.svg());
    writePng(plot.png(), g.folder() / "subdivisions-error.png");
    f.extras = {"subdivisions-error.svg", "subdivisions-error.png"};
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
        for (NormalsMode mode : {NormalsMode::Face, NormalsMode::Vertex})
            panels.push_back(
                {g.render(objectScene(m, Shading::Gouraud, mode, n),
                          "normals-" + tag + (mode == NormalsMode::Face ? "-face" : "-vertex")),
                 tag + (mode == NormalsMode::Face ? ": face N" : ": vertex N")});
    }
    Figure f;
    f.name = "normals";
    f.lecture = "Suavitzat d'arestes: normal per cara vs normal per vertex";
    f.captionEn = "Face normals against smoothed vertex normals (the normalised sum of the "
                  "adjacent faces' normals), Gouraud-shaded, on a sphere, the teapot and a real "
                  "model (glmark2's bunny): the edges disappear inside, the silhouettes do not "
                  "change, since the geometry is the same.";
    f.captionCa = "Normal per cara contra normal per vèrtex: les arestes desapareixen a "
                  "l'interior, però la silueta no canvia (la geometria és la mateixa).";
    if (!haveBunny) {
        f.captionEn += " (The real model is left out: " + model.string() +
                       " is missing; apt-get install glmark2-data.)";
        f.captionCa += " (Falta el model real: " + model.string() + ".)";
    }
    f.composite = composePanels(panels, "Face normals vs vertex normals", 2);
    f.data = {{"real_model", haveBunny ? model.string() : ""}};
    g.add(std::move(f));
}

void finalExample(Gallery& g) {
    const int n = g.panelSize();
    Figure f;
    f.name = "final";
    f.lecture = "Exemple final: sense il·luminacio i il·luminacio en el VS versus FS";
    f.captionEn = "The final example: no lighting (the diffuse colour kd), lighting in the "
                  "vertex shader, lighting in the fragment shader; the floor's four corners miss "
                  "the close light's highlight per vertex.";
    f.captionCa = "Exemple final: sense il·luminació, il·luminació en el VS i en el FS.";
    f.composite =
        composePanels({{g.render(finalScene(Shading::None, n), "final-none"), "no lighting"},
                       {g.render(finalScene(Shading::Gouraud, n), "final-gouraud"), "in the VS"},
                       {g.render(finalScene(Shading::Phong, n), "final-phong"), "in the FS"}},
                      "No lighting vs VS vs FS");
    g.add(std::move(f));
}

} // namespace

std::vector<fs::path> writeFigures(const fs::path& folder, int panelSize) {
    Gallery g(folder, panelSize);
    modelTerms(g);
    whereComputed(g);
    flatGouraud(g);
    vsLimitation(g);
    subdivisions(g);
    normals(g);
    finalExample(g);
    return g.finish();
}

} // namespace llum::lecture

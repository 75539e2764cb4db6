#include "Commands.h"

#include "llum/core/Names.h"
#include "llum/core/Normals.h"
#include "llum/io/MeshExport.h"
#include "llum/io/ModelImport.h"

#include <map>
#include <memory>

namespace llum::cli {

void addNormalsCommand(CLI::App& app, Action& run) {
    struct Args {
        std::string input, output;
        Weighting weighting = Weighting::Uniform;
        std::string normals = "vertex";
    };
    auto args = std::make_shared<Args>();
    CLI::App* cmd = app.add_subcommand(
        "normals", "Compute a model's normals and write it as OBJ (v, vn and f a//n lines, its "
                   "materials in a .mtl beside it) or binary PLY, as the output's extension says");
    cmd->add_option("input", args->input, "model file")->required();
    cmd->add_option("-o,--output", args->output, "the mesh to write: .obj or .ply")->required();
    std::map<std::string, Weighting> weightings;
    for (const Named<Weighting>& w : namesOf<Weighting>())
        weightings.emplace(w.name, w.value);
    cmd->add_option("--weighting", args->weighting,
                    "how face normals are summed at a vertex: uniform (the lecture), area, angle")
        ->transform(CLI::CheckedTransformer(weightings))
        ->option_text("uniform|area|angle (default: uniform)");
    cmd->add_option("--normals", args->normals,
                    "vertex (smoothed, one vn per welded vertex) or face (one vn per corner)")
        ->check(CLI::IsMember({"vertex", "face"}));
    cmd->callback([args, &run] {
        run = [args] {
            meshFormatOf(args->output); // a wrong extension: a usage error before any work
            ImportedModel model = importModel(args->input);
            if (args->normals == "face") {
                model.mesh = expandFlat(model.mesh);
            } else {
                computeVertexNormals(model.mesh, args->weighting);
            }
            writeMesh(model.mesh, args->output,
                      args->normals == "face" ? ObjNormals::PerCorner : ObjNormals::PerWeldedVertex,
                      model.hasFileMaterials, &model.materialNames);
            return 0;
        };
    });
}

} // namespace llum::cli

#include "Commands.h"

#include "llum/ModelImport.h"
#include "llum/Normals.h"
#include "llum/ObjExport.h"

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
        "normals", "Compute a model's normals and write it as OBJ with v, vn and f a//n lines");
    cmd->add_option("input", args->input, "model file")->required();
    cmd->add_option("-o,--output", args->output, "the OBJ to write")->required();
    const std::map<std::string, Weighting> weightings = {
        {"uniform", Weighting::Uniform}, {"area", Weighting::Area}, {"angle", Weighting::Angle}};
    cmd->add_option("--weighting", args->weighting,
                    "how face normals are summed at a vertex: uniform (the lecture), area, angle")
        ->transform(CLI::CheckedTransformer(weightings))
        ->option_text("uniform|area|angle (default: uniform)");
    cmd->add_option("--normals", args->normals,
                    "vertex (smoothed, one vn per welded vertex) or face (one vn per corner)")
        ->check(CLI::IsMember({"vertex", "face"}));
    cmd->callback([args, &run] {
        run = [args] {
            ImportedModel model = importModel(args->input);
            if (args->normals == "face") {
                model.mesh = expandFlat(model.mesh);
            } else {
                computeVertexNormals(model.mesh, args->weighting);
            }
            writeObj(model.mesh, args->output,
                     args->normals == "face" ? ObjNormals::PerCorner : ObjNormals::PerWeldedVertex);
            return 0;
        };
    });
}

} // namespace llum::cli

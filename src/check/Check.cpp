// llum check: the student's program against llum's reference, probe by probe, and the
// nearest of llum's mutated variants as the diagnosis.
#include "CheckInternal.h"

#include "llum/Error.h"
#include "llum/GlRenderer.h"
#include "llum/ImageCompare.h"
#include "llum/Png.h"
#include "llum/StudentProgram.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

namespace llum::check {

namespace fs = std::filesystem;

namespace {

// The driver's log without the numbered source Program appends.
std::string shortError(const std::string& e) {
    const auto cut = e.find("\n--- ");
    return cut == std::string::npos ? e : e.substr(0, cut);
}

struct References {
    std::vector<Image> gouraud, phong;
    std::vector<std::vector<Image>> variants; // [variant][probe]
};

References renderReferences(const std::vector<Probe>& probes, const std::vector<int>& run,
                            const std::vector<Variant>& variants, const CheckOptions& options) {
    const int n = int(run.size()), perProbe = 2 + int(variants.size());
    std::unique_ptr<GlRenderer> gl;
    std::vector<std::unique_ptr<StudentRenderer>> programs(variants.size());
    std::vector<Interface> roles(variants.size());
    ChildJob job;
    job.count = n * perProbe;
    job.setup = [&] {
        gl = std::make_unique<GlRenderer>(UseCurrentContext{});
        return std::string();
    };
    job.draw = [&](int i) {
        Scene scene = probes[std::size_t(run[std::size_t(i / perProbe)])].scene;
        const int k = i % perProbe;
        if (k < 2) {
            scene.shading = k == 0 ? Shading::Gouraud : Shading::Phong;
            return gl->render(scene);
        }
        const std::size_t v = std::size_t(k - 2);
        if (!programs[v]) {
            programs[v] =
                std::make_unique<StudentRenderer>(variantSource(variants[v], options.lightSpace));
            roles[v] = mapInterface(programs[v]->attributes(), programs[v]->uniforms(), {});
        }
        return programs[v]->render(scene, roles[v], options.lightSpace);
    };
    // llum's own programs: a generous limit, they do not loop.
    const ChildOutcome o = runInChildren(job, std::max(60.0, options.timeoutSeconds));
    if (!o.setupError.empty())
        throw GlError("llum check: the reference does not render: " + o.setupError);
    References r;
    r.variants.assign(variants.size(), std::vector<Image>(probes.size()));
    r.gouraud.resize(probes.size());
    r.phong.resize(probes.size());
    for (int i = 0; i < job.count; ++i) {
        const ChildImage& c = o.images[std::size_t(i)];
        if (c.status != ProbeStatus::Pass)
            throw GlError("llum check: the reference does not render: " + c.reason);
        const std::size_t p = std::size_t(run[std::size_t(i / perProbe)]);
        const int k = i % perProbe;
        (k == 0 ? r.gouraud[p] : k == 1 ? r.phong[p] : r.variants[std::size_t(k - 2)][p]) = c.image;
    }
    return r;
}

std::string skipReason(const Probe& p, const Interface& roles) {
    if (!roles.find("vertex"))
        return "the program has no vertex position attribute llum can bind (see --names)";
    if (!p.skip.empty())
        return p.skip;
    if (int(p.scene.lights.size()) > std::max(1, roles.lightSlots()))
        return "needs " + std::to_string(p.scene.lights.size()) +
               " lights; the shader takes one (posFocus is not an array)";
    return "";
}

CheckReport runProbes(const ProgramSource& student, const CheckOptions& options,
                      CheckReport report);

} // namespace

const char* toString(ProbeStatus s) {
    switch (s) {
    case ProbeStatus::Pass:
        return "pass";
    case ProbeStatus::Fail:
        return "FAIL";
    case ProbeStatus::Skipped:
        return "skipped";
    case ProbeStatus::Inconclusive:
        return "inconclusive";
    case ProbeStatus::Timeout:
        return "TIMEOUT";
    case ProbeStatus::Crashed:
        return "CRASHED";
    }
    return "?";
}

CheckReport checkShaders(const fs::path& vertexFile, const fs::path& fragmentFile,
                         const CheckOptions& options) {
    CheckReport report;
    report.vertexFile = vertexFile.string();
    report.fragmentFile = fragmentFile.string();
    report.lightSpace = options.lightSpace;
    const ProgramSource student{{{vertexFile.filename().string(), readShaderFile(vertexFile)}},
                                {{fragmentFile.filename().string(), readShaderFile(fragmentFile)}}};

    const Introspection in = introspect(student, options.timeoutSeconds);
    if (!in.error.empty()) {
        report.compileError = shortError(in.error);
        report.diagnoses.push_back({in.timedOut ? "timeout" : "compile-error", 1.0,
                                    in.timedOut ? "compiling timed out" : report.compileError});
        return report;
    }
    report.compiled = true;
    report.interface = mapInterface(in.attributes, in.uniforms, options.names);
    mapByUse(report.interface, student.vertex.front().second, student.fragment.front().second);
    assignValues(report.interface, in.uniforms, options.set);
    const Interface& roles = report.interface;
    CheckOptions effective = options;
    effective.lightSpace = lightSpaceFor(roles, options);
    if (effective.lightSpace != options.lightSpace)
        report.notes.push_back("the light position's name " +
                               roles.find("posFocus")->variable.name + " says " +
                               roles.find("posFocus")->spaceHint + ": checked as --light-space " +
                               (effective.lightSpace == LightSpace::Eye ? "eye" : "world"));
    report.lightSpace = effective.lightSpace;
    return runProbes(student, effective, std::move(report));
}

namespace {

CheckReport runProbes(const ProgramSource& student, const CheckOptions& options,
                      CheckReport report) {
    const Interface& roles = report.interface;

    std::vector<Probe> probes = makeProbes(options.size);
    fitFixed(student, roles, options, probes, report);
    std::vector<int> run;
    for (std::size_t i = 0; i < probes.size(); ++i) {
        ProbeResult r;
        r.probe = probes[i].id;
        r.purpose = probes[i].purpose;
        r.reason = skipReason(probes[i], roles);
        if (r.reason.empty())
            run.push_back(int(i));
        report.probes.push_back(r);
    }
    if (run.empty())
        return report;

    std::shared_ptr<StudentRenderer> sr;
    ChildJob job{int(run.size()),
                 [&] {
                     sr = std::make_shared<StudentRenderer>(student);
                     return std::string();
                 },
                 [&](int i) {
                     return sr->render(probes[std::size_t(run[std::size_t(i)])].scene, roles,
                                       options.lightSpace);
                 },
                 {}};
    const ChildOutcome mine = runInChildren(job, options.timeoutSeconds);
    // The program compiled in introspection: a setup that fails now is the machine (a compile
    // over the time limit under load) or the driver, not a verdict on the student.
    if (!mine.setupError.empty())
        throw GlError("llum check: the student's program does not render: " + mine.setupError);
    std::vector<Image> studentImages(probes.size());
    bool timedOut = false;
    for (std::size_t k = 0; k < run.size(); ++k) {
        ProbeResult& r = report.probes[std::size_t(run[k])];
        r.status = mine.images[k].status;
        r.reason = mine.images[k].reason;
        timedOut |= r.status == ProbeStatus::Timeout;
        if (r.status == ProbeStatus::Pass)
            studentImages[std::size_t(run[k])] = mine.images[k].image;
    }

    const std::vector<Variant> variants = makeVariants(roles.lightSlots());
    const References refs = renderReferences(probes, run, variants, options);
    const Nearest nearest = diagnose(variants, refs.variants, studentImages);
    const bool perVertex = nearest.best && nearest.best->perVertex;
    if (nearest.best)
        report.nearestVariant = nearest.best->name;

    bool anyFail = false, anyPass = false;
    if (!options.outDir.empty())
        fs::create_directories(options.outDir);
    for (int p : run) {
        ProbeResult& r = report.probes[std::size_t(p)];
        if (r.status != ProbeStatus::Pass) {
            anyFail = true;
            continue;
        }
        const Image& ref = perVertex ? refs.gouraud[std::size_t(p)] : refs.phong[std::size_t(p)];
        const ImageComparison c =
            compareImages(studentImages[std::size_t(p)], ref, options.maxDiff);
        r.meanDiff = c.meanDiff;
        r.maxDiff = c.maxDiff;
        r.fractionOver = c.fractionOver;
        r.status = c.passes(options.maxFraction) ? ProbeStatus::Pass : ProbeStatus::Fail;
        (r.status == ProbeStatus::Pass ? anyPass : anyFail) = true;
        if (!options.outDir.empty()) {
            const fs::path base = options.outDir / r.probe;
            r.studentImage = base.string() + "-student.png";
            r.referenceImage = base.string() + "-reference.png";
            r.diffImage = base.string() + "-diff.png";
            writePng(studentImages[std::size_t(p)], r.studentImage);
            writePng(ref, r.referenceImage);
            writePng(c.heatMap, r.diffImage);
        }
    }
    const bool probesPass = anyPass && !anyFail;
    report.passed = probesPass && report.diagnoses.empty();

    std::vector<Diagnosis> found = nearest.diagnoses;
    if (!report.passed && anyFail && found.size() == 1 && !timedOut)
        found.push_back({"wrong-formula", 0.5,
                         "differs from llum's reference in a way none of its known mistakes "
                         "explains"});
    if (probesPass && found.size() > 1)
        found.resize(1); // within tolerance of the reference: the nearest mutation is noise
    if (timedOut)
        found.push_back({"timeout", 1.0, "a probe timed out (an endless loop in the shader?)"});
    report.diagnoses.insert(report.diagnoses.begin(), found.begin(), found.end());
    return report;
}

} // namespace

} // namespace llum::check

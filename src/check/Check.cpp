// llum check: the student's program against llum's reference, probe by probe, and the
// nearest of llum's mutated variants as the diagnosis.
#include "CheckInternal.h"

#include "llum/check/StudentProgram.h"
#include "llum/core/Error.h"
#include "llum/core/ImageCompare.h"
#include "llum/core/Names.h"
#include "llum/gl/GlRenderer.h"
#include "llum/io/Png.h"
#include "llum/scene/SceneLoader.h"
#include "llum/scene/SceneWriter.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <unordered_map>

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

// llum's own images (gouraud, phong, each variant) of a probe scene depend on nothing of the
// student's but the scene (the constants read back from the shader go into it): a batch's
// submissions share them. Each is kept by its scene (as a scene file, and its meshes' bytes),
// what drew it and the light space, up to a bound on the bytes kept. Its threads look up and
// fill it at once.
class ReferenceCache {
  public:
    std::optional<Image> find(const std::string& key) {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = images_.find(key);
        return it == images_.end() ? std::nullopt : std::optional<Image>(it->second);
    }
    void add(const std::string& key, const Image& image) {
        std::lock_guard<std::mutex> lock(mutex_);
        const std::size_t bytes = image.pixels.size() + key.size();
        if (bytes_ + bytes > MAX_BYTES || images_.count(key))
            return;
        images_.emplace(key, image);
        bytes_ += bytes;
    }

  private:
    static constexpr std::size_t MAX_BYTES = std::size_t{128} << 20;
    std::mutex mutex_;
    std::unordered_map<std::string, Image> images_;
    std::size_t bytes_ = 0;
};

ReferenceCache& referenceCache() {
    static ReferenceCache cache;
    return cache;
}

// What a probe's images are kept by: its scene as a scene file and its meshes' bytes (FNV-1a),
// or "" when the scene cannot be written (nothing kept then).
std::string sceneKey(const Scene& scene) {
    std::string key;
    try {
        key = sceneJson(scene, "/");
    } catch (const std::exception&) {
        return "";
    }
    std::uint64_t h = 0xcbf29ce484222325ull;
    auto bytes = [&h](const void* data, std::size_t n) {
        const auto* b = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < n; ++i)
            h = (h ^ b[i]) * 0x100000001b3ull;
    };
    for (const Object& o : scene.objects) {
        const Mesh& m = o.mesh;
        for (const auto* v : {&m.positions, &m.normals, &m.ambient, &m.diffuse, &m.specular})
            bytes(v->data(), v->size() * sizeof(glm::vec3));
        bytes(m.shininess.data(), m.shininess.size() * sizeof(float));
        bytes(m.indices.data(), m.indices.size() * sizeof(std::uint32_t));
        bytes(&o.transform, sizeof o.transform);
    }
    return key + "#" + std::to_string(h);
}

References renderReferences(const std::vector<Probe>& probes, const std::vector<int>& run,
                            const std::vector<Variant>& variants, const CheckOptions& options) {
    const int perProbe = 2 + int(variants.size());
    References r;
    r.variants.assign(variants.size(), std::vector<Image>(probes.size()));
    r.gouraud.resize(probes.size());
    r.phong.resize(probes.size());
    auto slot = [&](std::size_t p, int k) -> Image& {
        return k == 0 ? r.gouraud[p] : k == 1 ? r.phong[p] : r.variants[std::size_t(k - 2)][p];
    };
    // Each image's key; those the cache has are taken from it, the others drawn.
    std::vector<std::pair<std::size_t, int>> todo; // (probe, what)
    std::vector<std::string> keys;
    ReferenceCache& cache = referenceCache();
    const std::string space(format(options.lightSpace));
    for (int p : run) {
        const std::string scene = sceneKey(probes[std::size_t(p)].scene);
        for (int k = 0; k < perProbe; ++k) {
            const std::string what =
                k == 0   ? std::string("gouraud")
                : k == 1 ? std::string("phong")
                         : (variants[std::size_t(k - 2)].perVertex ? "vertex " : "fragment ") +
                               variants[std::size_t(k - 2)].define;
            std::string key = scene.empty() ? "" : what + "|" + space + "|" + scene;
            if (!key.empty())
                if (std::optional<Image> hit = cache.find(key)) {
                    slot(std::size_t(p), k) = std::move(*hit);
                    continue;
                }
            todo.push_back({std::size_t(p), k});
            keys.push_back(std::move(key));
        }
    }
    if (todo.empty())
        return r;

    std::unique_ptr<GlRenderer> gl;
    std::vector<std::unique_ptr<StudentRenderer>> programs(variants.size());
    std::vector<Interface> roles(variants.size());
    ChildJob job;
    job.count = int(todo.size());
    job.setup = [&] {
        gl = std::make_unique<GlRenderer>(UseCurrentContext{});
        return std::string();
    };
    job.draw = [&](int i) {
        const auto [p, k] = todo[std::size_t(i)];
        Scene scene = probes[p].scene;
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
    // llum's own programs: a generous limit, they do not loop; not the submission's time.
    job.own = true;
    const BudgetPause pause;
    const ChildOutcome o = runInChildren(job, std::max(60.0, options.timeoutSeconds));
    if (!o.setupError.empty())
        throw GlError("llum check: the reference does not render: " + o.setupError);
    for (int i = 0; i < job.count; ++i) {
        const ChildImage& c = o.images[std::size_t(i)];
        if (c.status != ProbeStatus::Pass)
            throw GlError("llum check: the reference does not render: " + c.reason);
        slot(todo[std::size_t(i)].first, todo[std::size_t(i)].second) = c.image;
        if (!keys[std::size_t(i)].empty())
            cache.add(keys[std::size_t(i)], c.image);
    }
    return r;
}

// The peeling search (runProbes): a nearest variant farther than this mean channel difference
// (0..255) from the student's images is tried with one more mistake, and a variant with one
// more is taken only if it is nearer than PEEL_GAIN times the distance before.
constexpr double PEEL_RESIDUAL = 1.0;
constexpr double PEEL_GAIN = 0.6;
constexpr int PEEL_ROUNDS = 2;
// Extended: the PEEL_FROM nearest variants of each stage, of a stage whose nearest is within
// PEEL_STAGE times the distance of the nearest of all.
constexpr int PEEL_FROM = 2;
constexpr double PEEL_STAGE = 2.0;

// A feature probe fails where more than this share of its feature's pixels differ.
constexpr double FEATURE_FRACTION = 0.1;

// The pixels where the reference and the reference without the feature differ by more than
// maxDiff (the feature's), and how many of them the student's image misses by more than it.
struct FeatureComparison {
    int pixels = 0, over = 0;
};
FeatureComparison compareFeature(const Image& student, const Image& reference, const Image& bare,
                                 int maxDiff) {
    FeatureComparison f;
    if (student.width != reference.width || bare.width != reference.width ||
        student.height != reference.height || bare.height != reference.height)
        return f;
    auto differ = [maxDiff](glm::u8vec4 a, glm::u8vec4 b) {
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(a[c]) - int(b[c])) > maxDiff)
                return true;
        return false;
    };
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x) {
            if (!differ(reference.at(x, y), bare.at(x, y)))
                continue;
            ++f.pixels;
            f.over += differ(student.at(x, y), reference.at(x, y));
        }
    return f;
}

// The same mistakes at the same stage, in any order.
bool sameMistakes(const Variant& a, const Variant& b) {
    if (a.perVertex != b.perVertex)
        return false;
    auto sorted = [](const std::string& define) {
        std::istringstream in(define);
        std::vector<std::string> d;
        for (std::string x; in >> x;)
            d.push_back(x);
        std::sort(d.begin(), d.end());
        return d;
    };
    return sorted(a.define) == sorted(b.define);
}

std::string skipReason(const Probe& p, const Interface& roles) {
    if (!roles.find("vertex"))
        return "the program has no vertex position attribute llum can bind (see --names)";
    if (!p.skip.empty())
        return p.skip;
    if (!p.programLights && int(p.scene.lights.size()) > std::max(1, roles.lightSlots()))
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

namespace {

// One check of the student's program under `options`.
CheckReport checkSource(ProgramSource student, const CheckOptions& options, CheckReport report) {

    const Introspection in = introspect(student, options.timeoutSeconds);
    if (!in.error.empty()) {
        report.compileError = shortError(in.error);
        const bool memory = in.error.rfind("ran out of memory", 0) == 0;
        report.diagnoses.push_back({in.timedOut ? "timeout"
                                    : memory    ? "out-of-memory"
                                                : "compile-error",
                                    1.0,
                                    in.timedOut ? "compiling timed out" : report.compileError});
        return report;
    }
    report.compiled = true;
    report.interface = mapInterface(in.attributes, in.uniforms, options.names);
    mapByUse(report.interface, student.vertex.front().second, student.fragment.front().second);
    assignValues(report.interface, in.uniforms, options.set);
    for (std::string& n : chooseSwitches(report.interface, student.vertex.front().second,
                                         student.fragment.front().second))
        report.notes.push_back(std::move(n));
    // A switch's branch under which no statement reads the light's position uniform (a light
    // fixed in the shader there): the light is read from the program or back from its images.
    if (!lightReadUnderValues(report.interface, student.vertex.front().second,
                              student.fragment.front().second))
        if (const RoleBinding* light = report.interface.find("posFocus")) {
            report.notes.push_back("under this branch no statement reads " + light->variable.name +
                                   ": the light is the one the shader fixes there");
            std::erase_if(report.interface.bound,
                          [](const RoleBinding& b) { return b.role == "posFocus"; });
        }
    for (std::string& n : specialiseConstantLights(student, report.interface))
        report.notes.push_back(std::move(n));
    for (std::string& n : switchOffExtraLights(report.interface, student.vertex.front().second,
                                               student.fragment.front().second))
        report.notes.push_back(std::move(n));
    const Interface& roles = report.interface;
    CheckOptions effective = options;
    effective.lightSpace = lightSpaceFor(roles, options);
    if (effective.lightSpace != options.lightSpace)
        report.notes.push_back("the light position's name " +
                               roles.find("posFocus")->variable.name + " says " +
                               roles.find("posFocus")->spaceHint + ": checked as --light-space " +
                               std::string(format(effective.lightSpace)));
    // The exercise's first light: a camera light is given in SCO (--light-space eye), a scene
    // light in SCA, unless --light-space says.
    if (options.exercise.given && !options.exercise.lights.empty() && !options.lightSpaceGiven) {
        effective.lightSpace =
            options.exercise.lights.front() == "camera" ? LightSpace::Eye : LightSpace::World;
        report.notes.push_back("the exercise " + options.exercise.file + " asks " +
                               options.exercise.stage + " lighting, its first light a " +
                               options.exercise.lights.front() + " light: checked as " +
                               "--light-space " + std::string(format(effective.lightSpace)));
    }
    report.lightSpace = effective.lightSpace;
    report = runProbes(student, effective, std::move(report));
    if (!options.exercise.given) // last: the notes before it are the ones tests index
        report.notes.push_back(std::string("no --exercise: either stage is accepted, the light "
                                           "is checked as given in ") +
                               (report.lightSpace == LightSpace::Eye ? "SCO" : "SCA"));
    // The stage the exercise asks: the program's reading, else the images' nearest.
    if (options.exercise.given && options.exercise.stage != "either" && report.compiled) {
        std::string stage = report.program.stage;
        bool fromProgram = !stage.empty();
        if (stage.empty())
            for (const Diagnosis& d : report.diagnoses)
                if (d.id == "per-vertex" || d.id == "per-fragment")
                    stage = d.id;
        if (!stage.empty() && stage != options.exercise.stage) {
            report.diagnoses.push_back(
                {"wrong-stage", fromProgram ? 0.95 : 0.7,
                 "the lighting is computed " + stage + " (" +
                     (fromProgram ? "read from the program" : "from the images") +
                     "); the exercise asks " + options.exercise.stage});
            report.passed = false;
        }
    }
    return report;
}

// A diagnosis that names a mistake (not the stage).
bool namesAMistake(const Diagnosis& d) {
    return d.id != "per-vertex" && d.id != "per-fragment" && d.id != "stage-unknown";
}

} // namespace

CheckReport checkShaders(const fs::path& vertexFile, const fs::path& fragmentFile,
                         const CheckOptions& options) {
    CheckReport start;
    start.vertexFile = vertexFile.string();
    start.fragmentFile = fragmentFile.string();
    start.lightSpace = options.lightSpace;
    const ProgramSource student{
        {{vertexFile.filename().string(), readShaderFile(vertexFile, options.followSymlinks)}},
        {{fragmentFile.filename().string(), readShaderFile(fragmentFile, options.followSymlinks)}}};
    CheckReport report = checkSource(student, options, start);
    if (!report.compiled)
        return report;
    // Every branch of a switch uniform: the check again under a value of each other side,
    // its verdict reported and its mistakes named with the branch.
    for (const Switch& sw : findSwitches(report.interface, student.vertex.front().second,
                                         student.fragment.front().second)) {
        const std::string judged = verdict(report);
        std::string line = "every branch of " + sw.name + " checked:";
        for (const SwitchBranch& b : sw.branches) {
            if (b.current) {
                line += " " + b.text + ": " + judged + " (the check above);";
                continue;
            }
            CheckOptions sub = options;
            sub.set[sw.name] = {float(b.value)};
            const CheckReport r = checkSource(student, sub, start);
            const std::string v = verdict(r);
            std::string named;
            for (const Diagnosis& d : r.diagnoses)
                if (namesAMistake(d))
                    named += (named.empty() ? "" : ", ") + d.id;
            line += " " + b.text + ": " + v + (named.empty() ? "" : " (" + named + ")") + ";";
            if (v == "pass")
                continue;
            report.passed = false;
            for (Diagnosis d : r.diagnoses)
                if (namesAMistake(d)) {
                    d.text = b.text + ": " + d.text;
                    report.diagnoses.push_back(std::move(d));
                }
        }
        line.back() = '.';
        report.notes.push_back(line + " --set " + sw.name + "=... checks one alone");
    }
    return report;
}

namespace {

// Where a check's time goes, each stage's wall time, printed to stderr at the end of the
// probes when LLUM_CHECK_TIMES is set (bench/check-times.sh).
class StageTimes {
  public:
    void mark(const char* stage) {
        const auto now = std::chrono::steady_clock::now();
        text_ += std::string(text_.empty() ? "" : ", ") + stage + " " +
                 std::to_string(std::chrono::duration<double>(now - last_).count()).substr(0, 5) +
                 " s";
        last_ = now;
    }
    ~StageTimes() {
        if (std::getenv("LLUM_CHECK_TIMES"))
            std::fprintf(stderr, "llum check: times: %s\n", text_.c_str());
    }

  private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
    std::string text_;
};

// What the probes draw where the program fixes it itself, for the trace probe.
TraceFixed traceFixed(const CheckReport& report, const std::vector<Probe>& probes) {
    TraceFixed f;
    const FixedLight& l = report.fixedLight;
    if (!report.interface.find("posFocus") && l.fitted && !l.directional) {
        f.light = true;
        f.world = l.world;
        f.position = {l.position[0], l.position[1], l.position[2]};
    }
    if (probes.empty() || probes.front().scene.lights.empty())
        return f;
    if (!report.interface.find("If") && f.light) {
        f.colour = true;
        f.color = l.colorFitted ? glm::vec3(l.color[0], l.color[1], l.color[2])
                                : probes.front().scene.lights[0].color;
    }
    if (!report.interface.find("Ia")) {
        f.ambient = true;
        f.ambientValue = probes.front().scene.ambient;
    }
    return f;
}

CheckReport runProbes(const ProgramSource& student, const CheckOptions& options,
                      CheckReport report) {
    const Interface& roles = report.interface;

    std::vector<Probe> probes = makeProbes(options.size);
    if (options.view || options.up != UpAxis::Auto) { // --view, --up: as render takes them
        LoadOptions moved;
        moved.view = options.view;
        moved.up = options.up;
        for (Probe& p : probes)
            applyView(p.scene.camera, moved);
    }
    StageTimes times;
    fitFixed(student, roles, options, probes, report);
    times.mark("calibration");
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
    if (run.empty()) {
        // No probe could run (the light adds nothing to the calibration quad, say): what the
        // program's values show is the diagnosis, where they show one.
        report.program = readProgram(student, roles, options, traceFixed(report, probes));
        if (report.program.read && !report.program.diagnoses.empty()) {
            std::erase_if(report.diagnoses, [](const Diagnosis& d) { return d.id == "no-light"; });
            report.diagnoses.push_back(
                {report.program.stage, 0.95,
                 "lighting computed in the " +
                     std::string(report.program.stage == "per-vertex" ? "vertex" : "fragment") +
                     " shader (read from the program)"});
            report.diagnoses.insert(report.diagnoses.end(), report.program.diagnoses.begin(),
                                    report.program.diagnoses.end());
        }
        return report;
    }
    if (!probes.front().timedOut.empty()) { // a loop: it has had its time already
        for (int p : run) {
            report.probes[std::size_t(p)].status = ProbeStatus::Timeout;
            report.probes[std::size_t(p)].reason = probes.front().timedOut;
        }
        report.diagnoses.push_back(
            {"timeout", 1.0, "a render timed out (an endless loop in the shader?)"});
        return report;
    }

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
    job.maxTimeouts = 1; // a loop on one probe is the verdict "error": no need to wait out all
    const ChildOutcome mine = runInChildren(job, options.timeoutSeconds);
    times.mark("student's probes");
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

    std::vector<Variant> variants = makeVariants(roles.lightSlots());
    References refs = renderReferences(probes, run, variants, options);
    times.mark("references and variants");
    Nearest nearest = diagnose(variants, refs.variants, studentImages);
    // Peeling: while the nearest variant leaves a difference, the nearest of each stage is
    // tried with one more mistake; one that brings the student nearer by a clear margin is
    // kept (three mistakes at most: two rounds after the first).
    for (int round = 0; round < PEEL_ROUNDS && nearest.best && nearest.distance > PEEL_RESIDUAL;
         ++round) {
        std::vector<Variant> more;
        // The PEEL_FROM nearest of each stage whose nearest is within PEEL_STAGE of the best.
        std::vector<std::pair<double, std::size_t>> byDistance;
        for (std::size_t v = 0; v < variants.size(); ++v)
            byDistance.push_back({imagesDistance(studentImages, refs.variants[v]), v});
        std::sort(byDistance.begin(), byDistance.end());
        for (bool perVertex : {false, true}) {
            int taken = 0;
            for (const auto& [d, v] : byDistance) {
                if (variants[v].perVertex != perVertex)
                    continue;
                if (taken == 0 && d > PEEL_STAGE * nearest.distance)
                    break;
                for (Variant& e : extendVariant(variants[v], roles.lightSlots()))
                    if (std::none_of(variants.begin(), variants.end(),
                                     [&](const Variant& x) { return sameMistakes(x, e); }) &&
                        std::none_of(more.begin(), more.end(),
                                     [&](const Variant& x) { return sameMistakes(x, e); }))
                        more.push_back(std::move(e));
                if (++taken == PEEL_FROM)
                    break;
            }
        }
        if (more.empty())
            break;
        const References extra = renderReferences(probes, run, more, options);
        std::vector<Variant> tried = variants;
        std::vector<std::vector<Image>> images = refs.variants;
        tried.insert(tried.end(), more.begin(), more.end());
        images.insert(images.end(), extra.variants.begin(), extra.variants.end());
        const Nearest n = diagnose(tried, images, studentImages);
        if (!n.best || n.distance >= PEEL_GAIN * nearest.distance)
            break; // no clearly nearer: the first answer stands
        variants = std::move(tried);
        refs.variants = std::move(images);
        nearest = diagnose(variants, refs.variants, studentImages);
    }
    const bool perVertex = nearest.best && nearest.best->perVertex;
    if (nearest.best)
        report.nearestVariant = nearest.best->name;

    // Each feature probe's reference without its feature (ks = 0, or Ia = 0): where the two
    // differ is where the feature lives, and the student's image is compared there too.
    std::vector<Probe> without = probes;
    std::vector<int> featureRun;
    for (int p : run) {
        Probe& w = without[std::size_t(p)];
        if (w.feature == Probe::Feature::None || studentImages[std::size_t(p)].width == 0)
            continue;
        if (w.feature == Probe::Feature::Ambient)
            w.scene.ambient = glm::vec3(0.0f);
        else
            for (Object& o : w.scene.objects)
                std::fill(o.mesh.specular.begin(), o.mesh.specular.end(), glm::vec3(0.0f));
        featureRun.push_back(p);
    }
    times.mark("peeling");
    const References featureless =
        featureRun.empty() ? References{} : renderReferences(without, featureRun, {}, options);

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
        if (r.status == ProbeStatus::Pass &&
            std::find(featureRun.begin(), featureRun.end(), p) != featureRun.end()) {
            const Image& bare =
                perVertex ? featureless.gouraud[std::size_t(p)] : featureless.phong[std::size_t(p)];
            const FeatureComparison f =
                compareFeature(studentImages[std::size_t(p)], ref, bare, options.maxDiff);
            if (f.pixels > 0 && double(f.over) > FEATURE_FRACTION * double(f.pixels)) {
                r.status = ProbeStatus::Fail;
                r.reason = std::string(probes[std::size_t(p)].feature == Probe::Feature::Ambient
                                           ? "the ambient light's"
                                           : "the highlight's") +
                           " pixels: " + std::to_string(f.over) + " of " +
                           std::to_string(f.pixels) + " differ";
            }
        }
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
    // The program read: its traced values decide the mistakes, each at its line; the images'
    // nearest variant stays the witness where the program shows none.
    if (!timedOut) {
        // Each light judged: the one llum maps here (the others' statements name nothing),
        // then each other one on its own.
        TraceFixed fixed = traceFixed(report, probes);
        const std::vector<ExtraLight> extras = extraLights(roles, options);
        std::vector<std::string> others;
        for (const ExtraLight& x : extras)
            others.insert(others.end(), {x.colour, x.position});
        if (!extras.empty())
            fixed.otherLines =
                otherLightLines(student.vertex.front().second, student.fragment.front().second,
                                lightUniforms(roles), others);
        times.mark("features");
        report.program = readProgram(student, roles, options, fixed);
        times.mark("reading");
        if (report.program.read && !extras.empty()) {
            judgeExtraLights(student, extras, options, fixed, report);
            times.mark("extra lights");
        }
        const ProgramReading& pr = report.program;
        // The mistakes the reading checks; the images' others stay, as their witness.
        static const std::vector<std::string> checked = {"light-not-in-eye-space",
                                                         "light-as-direction",
                                                         "light-w-zero",
                                                         "light-times-model",
                                                         "reflect-wrong-sign",
                                                         "normal-not-transformed",
                                                         "normal-matrix",
                                                         "view-from-model-vertex",
                                                         "view-wrong-sign",
                                                         "no-specular",
                                                         "no-ambient",
                                                         "no-diffuse",
                                                         "ambient-without-ka",
                                                         "ambient-per-light",
                                                         "normal-not-renormalized",
                                                         "specular-without-gate",
                                                         "ambient-diffuse-twice",
                                                         "wrong-exponent",
                                                         "uninitialised-variable"};
        auto isChecked = [&](const std::string& id) {
            return std::find(checked.begin(), checked.end(), id) != checked.end() &&
                   std::find(pr.unchecked.begin(), pr.unchecked.end(), id) == pr.unchecked.end();
        };
        auto named = [&](const std::string& id) {
            return std::any_of(pr.diagnoses.begin(), pr.diagnoses.end(),
                               [&](const Diagnosis& d) { return d.id == id; });
        };
        if (pr.read && !pr.diagnoses.empty()) {
            std::vector<Diagnosis> decided;
            const std::string stageText =
                pr.stage == "per-vertex"
                    ? "lighting computed in the vertex shader (read from the program)"
                    : "lighting computed in the fragment shader (read from the program)";
            decided.push_back({pr.stage, 0.95, stageText});
            decided.insert(decided.end(), pr.diagnoses.begin(), pr.diagnoses.end());
            for (const Diagnosis& d : found)
                if (d.id != "per-vertex" && d.id != "per-fragment" && d.id != "stage-unknown" &&
                    d.id != "wrong-formula" && !isChecked(d.id) && !named(d.id) &&
                    d.confidence >= 0.5) {
                    decided.push_back(d);
                    decided.back().text += " (from the images: the program's values do not "
                                           "check this one)";
                }
            // A difference the reading's mistakes do not explain stays named.
            for (const Diagnosis& d : found)
                if (d.id == "wrong-formula" &&
                    std::none_of(pr.diagnoses.begin(), pr.diagnoses.end(),
                                 [](const Diagnosis& x) { return x.id.rfind("no-", 0) == 0; }))
                    decided.push_back(d);
            found = std::move(decided);
            report.passed = false;
            // What the fit read back and the program explains (a term missing) goes.
            const bool termMissing =
                std::any_of(pr.diagnoses.begin(), pr.diagnoses.end(),
                            [](const Diagnosis& x) { return x.id.rfind("no-", 0) == 0; });
            if (termMissing)
                std::erase_if(report.diagnoses,
                              [](const Diagnosis& d) { return d.id == "wrong-formula"; });
        } else if (pr.read) {
            // The images name a mistake the program's values do not show: not sure.
            for (Diagnosis& d : found)
                if (isChecked(d.id)) {
                    d.confidence = std::min(d.confidence, 0.5);
                    d.text += " (not sure: the program's traced values do not show it; the "
                              "images' nearest variant does)";
                }
        }
    }
    if (timedOut)
        found.push_back({"timeout", 1.0, "a probe timed out (an endless loop in the shader?)"});
    report.diagnoses.insert(report.diagnoses.begin(), found.begin(), found.end());
    return report;
}

} // namespace

} // namespace llum::check

#pragma once

#include "llum/core/Error.h"
#include "llum/core/Messages.h"
#include "llum/core/Scene.h"
#include "llum/scene/ViewChoice.h"

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace llum::check {

/// Where the student's shader expects the light position (the lecture: world, multiplied
/// by `view` in the shader): a scene light's Space, named in llum/core/Names.h.
using LightSpace = Space;

/// How a batch grades (docs/teachers.md, "Rubric"): the exercise file's `rubric`, or the
/// default one (a pass `max`, a fail up to `failFraction` of it by the probes that pass, a
/// pair that does not compile 0).
struct Rubric {
    bool given = false;        ///< from the exercise file
    double max = 10.0;         ///< the grade of a pass (the default: --points)
    bool maxGiven = false;     ///< `max` is the file's, not --points'
    double failFraction = 0.5; ///< the default's share of `max` a fail can reach
    /// A pair that does not compile or link, or whose probe timed out or crashed: no grade
    /// (for the teacher) instead of 0.
    bool errorBlank = false;
    /// Points for each probe that passes (probe id -> points): a fail's grade is their sum
    /// when any is given, instead of max.
    std::map<std::string, double> probes;
    /// Points for each mistake named (diagnosis id -> points, negative: taken off a fail's
    /// grade), e.g. light-not-in-eye-space: -3.
    std::map<std::string, double> mistakes;
};

/// What an exercise asks (`--exercise FILE`, docs/check.md "Exercises"): the stage, each
/// light's kind and the specular model.
struct Exercise {
    bool given = false;
    std::string file;
    std::string stage = "either"; ///< "per-vertex", "per-fragment" or "either"
    /// Each light's kind: "scene" (given in SCA, moves with the scene) or "camera" (fixed at
    /// the eye, given in SCO).
    std::vector<std::string> lights;
    std::string specular = "phong";
    Rubric rubric; ///< the file's `rubric`, or the default
};

/// Reads an exercise file: {"stage": ..., "lights": [{"kind": "scene"|"camera"}, ...],
/// "specular": "phong"}. Throws UsageError naming the file and the key.
Exercise readExerciseFile(const std::filesystem::path& path);

struct CheckOptions {
    LightSpace lightSpace = LightSpace::World;
    /// Set when the user chose lightSpace: then a name's hint (posFocusSCO) does not change it.
    bool lightSpaceGiven = false;
    /// Role (the lecture's name: "posFocus", "If", "Ia", "proj", ...) -> the student's name;
    /// overrides what the synonyms find (docs/check.md lists the roles).
    std::map<std::string, std::string> names;
    double timeoutSeconds = 10.0; ///< per probe, for each student render
    int size = 96;                ///< probe images are size x size
    int maxDiff = 3;              ///< per-channel threshold against the reference (0..255)
    double maxFraction = 0.01;    ///< fraction of pixels allowed over it
    std::filesystem::path outDir; ///< student, reference and diff images; empty: none
    /// --set NAME=VALUE: uniform ("k", or an array's element "k[2]") -> its components; wins
    /// over the roles and the neutral values.
    std::map<std::string, std::vector<float>> set;
    /// Whether a shader file that is a symbolic link is read (the batch: not unless
    /// --follow-symlinks).
    bool followSymlinks = true;
    Exercise exercise; ///< --exercise: what the verdict is about
    /// --view and --up: every probe's camera moved as render moves a scene file's (applyView):
    /// around its target, from the probe's own camera unless `up` names an axis.
    std::optional<ViewAngles> view;
    UpAxis up = UpAxis::Auto;
};

/// One active attribute or uniform of a linked program (glGetActiveAttrib/Uniform).
struct ActiveVariable {
    std::string name;  ///< as the driver reports it: arrays as "posFocus[0]"
    unsigned type = 0; ///< GL_FLOAT_VEC3, GL_FLOAT_MAT4, ...
    int size = 1;      ///< array length, 1 for a scalar
    bool operator==(const ActiveVariable&) const = default;
};

struct RoleBinding {
    std::string role; ///< the lecture's name
    ActiveVariable variable;
    bool fromNames = false; ///< given by --names, not found by synonym
    std::string spaceHint;  ///< "SCO" or "SCA" when the name says so (posFocusSCO), else empty
    /// Numbered lights (posFocus0, posFocus1, ...) mapped as an array: each element's own
    /// uniform, in order; `variable` is the first, its `size` their number. Empty otherwise.
    std::vector<std::string> numbered;
    bool fromUse = false; ///< found by how the source uses it (mapByUse), not by its name
};

/// A value llum gives a uniform that is no role: a neutral one (docs/check.md) or --set's.
struct UniformValue {
    std::string name; ///< "k", or an array's element "k[2]"
    unsigned type = 0;
    std::vector<float> value;
    bool fromSet = false;
    /// A vec3/vec4 whose name looks like a light position (posFocusNou, elMeuFocus): given, in
    /// every render, the scene's first light position as posFocus would be (`value` unused).
    bool scenePosition = false;
    /// A vec3/vec4 whose name says it is the observer's (posObs, posCamera, eyePos): given the
    /// camera's position, in SCA (or SCO, the origin, with --light-space eye; `value` unused).
    bool sceneEye = false;
};

/// The student's interface mapped to llum's roles.
struct Interface {
    std::vector<RoleBinding> bound;
    std::vector<std::string>
        missing; ///< roles with no active variable (fixed in the shader, or unused)
    std::vector<std::string> unmapped;    ///< active variables llum does not know: left at 0
    std::vector<ActiveVariable> leftover; ///< the unmapped uniforms themselves
    std::vector<UniformValue> values;     ///< set on every draw, after the roles
    std::vector<std::string> errors;      ///< --names entries that name nothing, wrong types

    const RoleBinding* find(const std::string& role) const;
    /// Number of lights the interface can take (the posFocus array's length; 0 without one).
    int lightSlots() const;
};

/// Maps active variables to roles: --names first, then known synonyms (case-insensitive),
/// each checked against the types the role allows. Never throws.
Interface mapInterface(const std::vector<ActiveVariable>& attributes,
                       const std::vector<ActiveVariable>& uniforms,
                       const std::map<std::string, std::string>& names);

/// The light's roles that no name gave (posFocus, If, Ia), found by how the two shaders'
/// source uses a leftover uniform (docs/check.md, "Names"): subtracted from the vertex's
/// position (or from a copy of it in another space) it is the light's position; in a product
/// with kd or ks the light's colour, with ka the ambient light. Plain copies, the varyings
/// between the stages and functions' parameters are followed. A uniform used in two of these
/// ways, or a role two uniforms fit, stays unmapped. Call it before assignValues.
void mapByUse(Interface& interface, const std::string& vertexSource,
              const std::string& fragmentSource);

/// Gives each leftover uniform its neutral value (1 for a float, int, bool or vector; the
/// identity for a matrix; every element of an array; the scene's light position for a
/// vec3/vec4 whose name looks like a light position) and applies `set` (--set) to any active
/// uniform, checking names and component counts; problems go to `errors`. Never throws.
void assignValues(Interface& interface, const std::vector<ActiveVariable>& uniforms,
                  const std::map<std::string, std::vector<float>>& set);

/// The switches read from the program (`uniform int mode` choosing between two lights or two
/// ways): each scalar uniform llum gave a neutral value (not --set) that a simple condition on
/// the way to the light's position tests is set to a value under which the light's position
/// is read, in both stages; one note each ("modeLlum = 0: ..."). Never throws.
std::vector<std::string> chooseSwitches(Interface& interface, const std::string& vertexSource,
                                        const std::string& fragmentSource);

/// Extra lights' colours: each vec3 uniform llum gave a neutral value (not --set) whose name
/// says it is a colour (col, intens, If...) and that the program reads, beside the light
/// colour llum maps, set to 0 so that the first light is judged alone; one note each.
std::vector<std::string> switchOffExtraLights(Interface& interface, const std::string& vertexSource,
                                              const std::string& fragmentSource);

/// Parses one --set argument, NAME=V[,V...] (true/false for 1/0). Throws UsageError.
std::pair<std::string, std::vector<float>> parseSetArgument(const std::string& text);

/// Reads a --names file: one JSON object of role -> name. Throws IoError / UsageError.
std::map<std::string, std::string> readNamesFile(const std::filesystem::path& path);

enum class ProbeStatus { Pass, Fail, Skipped, Inconclusive, Timeout, Crashed };
const char* toString(ProbeStatus s);

struct ProbeResult {
    std::string probe;   ///< id, e.g. "close-light"
    std::string purpose; ///< the mistake it shows
    ProbeStatus status = ProbeStatus::Skipped;
    std::string reason; ///< why skipped / inconclusive / timed out
    double meanDiff = 0.0;
    int maxDiff = 0;
    double fractionOver = 0.0;
    std::string studentImage, referenceImage, diffImage; ///< paths, when --out is given
};

/// One finding; `id` is one of the fixed ids documented in docs/check.md.
struct Diagnosis {
    std::string id;
    double confidence = 0.0; ///< 0..1, from the margin to the nearest alternative
    std::string text;
    /// Where the program makes the mistake, when it was read from the program: "vertex" or
    /// "fragment", and the line (1-based); empty and 0 for a diagnosis from the images.
    std::string file;
    int line = 0;
};

/// What llum read of the program itself (docs/check.md, "What llum reads"): the stage that
/// evaluates the lighting and the mistakes its traced values show, each at its line.
struct ProgramReading {
    bool read = false; ///< both stages read and traced
    std::string stage; ///< "per-vertex" or "per-fragment" (where the dot(N, L) is), or empty
    int pixels = 0;    ///< pixels traced
    std::vector<Diagnosis> diagnoses;
    std::vector<std::string> notes; ///< what could not be read or checked, and why
    /// Mistakes the trace probes could not show for this program (the gate with a camera
    /// light, a per-light term with one light): the images' finding on them stands.
    std::vector<std::string> unchecked;
};

/// The light a shader fixes (no uniform for its position), as read back by fitting renders of
/// a diffuse quad (docs/check.md).
struct FixedLight {
    bool fitted = false;
    bool directional = false;
    bool world = false; ///< fixed in the world (SCA); otherwise it moves with the camera (SCO)
    bool atEye = false; ///< at the camera itself (SCO origin)
    /// A point light: in SCA when `world`, else in SCO; a directional light: towards it.
    std::array<float, 3> position{};
    std::array<float, 3> color{}; ///< read back too when the colour is fixed
    bool colorFitted = false;
    double fitError = 0.0; ///< rms of the fit, 0..1 per channel
};

struct CheckReport {
    std::string vertexFile, fragmentFile;
    bool compiled = false;
    std::string compileError; ///< the driver's log, lines as FILE:LINE
    Interface interface;
    LightSpace lightSpace = LightSpace::World;
    /// Set when the user chose lightSpace: then a name's hint (posFocusSCO) does not change it.
    bool lightSpaceGiven = false;
    std::vector<std::string> notes; ///< fitted constants and other remarks
    FixedLight fixedLight;
    std::vector<ProbeResult> probes;
    std::vector<Diagnosis> diagnoses;
    std::string nearestVariant; ///< e.g. "per-vertex + light-not-in-eye-space"
    ProgramReading program;     ///< what the program itself says
    bool passed = false;
};

/// Checks a student's shader pair. Every GL call runs in child processes (each with its own
/// EGL context and a time limit per probe), so a shader that hangs or crashes the driver
/// only fails its probe. Throws IoError when a file cannot be read.
CheckReport checkShaders(const std::filesystem::path& vertexFile,
                         const std::filesystem::path& fragmentFile, const CheckOptions& options);

/// SPEC §5's verdict: "pass", "fail" (a probe fails or a mistake is named), "error" (does
/// not compile or link, a probe timed out or crashed) or "inconclusive" (nothing could run).
const char* verdict(const CheckReport& report);

std::string formatText(const CheckReport& report);
/// One JSON object: passed, interface, probes, diagnoses (id, confidence, text).
std::string formatJson(const CheckReport& report);
/// Reads formatJson's object back (what a program that ran `llum check --json` in a process
/// of its own needs): files, compiled and compile_error, light space, notes, fixed light,
/// probes, nearest variant, diagnoses and passed. The interface is not read back. Throws
/// ParseError naming `where` for text that is not such an object.
CheckReport readJsonReport(const std::string& text, const std::string& where);

struct BatchEntry {
    std::string student; ///< the subfolder's name, as it is (any bytes)
    std::string folder;  ///< where its images are: OUT/students/<folder> (safeName)
    /// Why it has no report: its files (none or several .vert/.frag, a symbolic link, not a
    /// regular file, ...), its budget, or llum's own failure ("llum's own error ...").
    std::string error;
    CheckReport report;
    /// From a Moodle name (`Laia Serra_123456_assignsubmission_file`): the full name (or
    /// "Participant", or the group's) and the participant id; empty otherwise.
    std::string fullName, participant;
    /// Which pair was checked and why, when the submission had a choice (docs/teachers.md).
    std::string pair;
    /// No usable pair was found (none, several, a link not followed, not a folder): `error`
    /// says why; the report counts these apart from the pairs that failed to compile or run.
    bool noPair = false;
    double seconds = 0.0; ///< the wall time its check took
};

struct BatchOptions {
    int jobs = 0;                 ///< submissions checked at once; 0: one per core
    std::filesystem::path moodle; ///< also write a Moodle grade import CSV here; empty: none
    double points = 10.0;         ///< the Moodle grade of a pass (docs/check.md: the scale)
    /// Whether symbolic links (a submission folder, a shader file) are followed; otherwise
    /// each is an error row naming it.
    bool followSymlinks = false;
    /// The time one submission may take in all (its own child processes); 0: the default,
    /// LLUM_CHECK_BUDGET seconds where it is set, else 15.
    double budgetSeconds = 0.0;
    /// Moodle's grading worksheet as downloaded: written back to `moodle` with the grades and
    /// feedback filled, every other field as read. Empty: a grade import CSV.
    std::filesystem::path moodleWorksheet;
    /// The worksheet's column names when they are not English: "IDENTIFIER,GRADE,FEEDBACK".
    std::string moodleColumns;
    /// The course's skeleton (--skeleton): a shader of it left unchanged is not the student's.
    std::filesystem::path skeleton;
    /// The report pages' and the feedback's language (--lang; llum/core/Messages.h): ids (verdicts,
    /// mistakes, CSV columns) stay as they are.
    Language language = Language::English;
};

/// The budget a submission gets for `budgetSeconds` (BatchOptions).
double submissionBudget(double budgetSeconds);

/// Checks every submission in `dir` (a folder, or an archive of one: Moodle's "Download all
/// submissions" zip), several at once: each subfolder, Moodle's flat files grouped by their
/// `<name>_<id>_assignsubmission_file_` prefix; inside one, its subfolders and archives are
/// searched and one .vert and one .frag chosen (docs/teachers.md), and writes report.csv and
/// report.html to `outDir` (each student's images under OUT/students/<safe name>/, each finished
/// row as OUT/rows/NNNNN.json as it finishes), and the Moodle CSV when asked. A bad submission is
/// one entry with `error`; the batch goes on. Throws check::Interrupted (after writing the reports
/// of the rows done) on SIGINT/SIGTERM once catchInterrupts is on.
std::vector<BatchEntry> checkBatch(const std::filesystem::path& dir, const CheckOptions& options,
                                   const std::filesystem::path& outDir,
                                   const BatchOptions& batch = {});

/// Invalid UTF-8 as U+FFFD and control characters as `\x1b` (C1 ones as `\u009b`); tabs
/// kept, and line ends when `keepNewlines`: what the terminal and the reports show of a
/// student's text.
std::string printable(const std::string& s, bool keepNewlines);

/// setrlimit on this process, for one that compiles or draws a student's program: address
/// space (2 GiB, LLUM_CHECK_MEMORY_MB; none under AddressSanitizer), CPU seconds (when > 0),
/// file size (256 MiB), open files (1024), no core dump. Only ever lowers a limit.
void limitThisProcess(int cpuSeconds);

/// SIGINT and SIGTERM set a flag instead of ending the process: the waits for llum check's
/// child processes see it, kill their child and throw Interrupted, so the temporary folders
/// go and a batch writes the reports of the rows it finished.
void catchInterrupts();
int interruptedBy(); ///< the signal caught, or 0
void throwIfInterrupted();
class Interrupted : public Error {
  public:
    explicit Interrupted(int signal);
    int signal() const { return signal_; }

  private:
    int signal_;
};

/// The verdict of a batch entry: "error" for a bad submission, else verdict(report).
const char* verdict(const BatchEntry& entry);
/// The Moodle grade of an entry (docs/check.md): pass `points`, fail up to half of it by the
/// probes that pass, a pair that does not compile 0; an inconclusive one and a submission
/// without a report (no usable pair, a link not followed, its budget, llum's own error) get
/// none (-1: graded by hand).
double moodleGrade(const BatchEntry& entry, double points);
/// The grade of an entry under `rubric` (docs/teachers.md, "Rubric"): a pass `max`; a fail,
/// without probe or mistake points, up to failFraction x max by the probes that pass; with
/// them, the passing probes' points (or max when none are given) plus each named mistake's
/// points, within [0, max]; a pair that does not compile 0 (none with errorBlank); -1 (none:
/// graded by hand) for an inconclusive one and a submission without a report.
double rubricGrade(const BatchEntry& entry, const Rubric& rubric);
/// One line naming the exercise and the rubric a grade comes from: "exercise
/// docs/exercises/scene-light.json, its rubric (max 10, ...)" or "no exercise, the default
/// rubric (max 10: a pass 10, a fail up to 5 by the probes that pass, a compile error 0)".
std::string gradingLine(const Exercise& exercise, const Rubric& rubric);
/// Gradescope's autograder results.json for one check (docs/teachers.md, "Gradescope"):
/// `score` (rubricGrade; none when it gives none), `output` (the verdict, the mistakes and
/// `grading`), and one test per probe that ran (`name` its id and purpose, `status`
/// passed/failed, `score` and `max_score` its rubric points or 0, `output` its result,
/// `visibility` visible).
std::string gradescopeJson(const BatchEntry& entry, const Rubric& rubric,
                           const std::string& grading);

} // namespace llum::check

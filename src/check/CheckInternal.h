#pragma once

// llum check's internals: probes, the student's program on a context, the reference and its
// mutated variants, the child processes, the diagnosis.
#include "llum/check/Check.h"
#include "llum/check/StudentRenderer.h"
#include "llum/core/Error.h"
#include "llum/core/Image.h"
#include "llum/core/Scene.h"

#include <glm/ext/vector_int4.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace llum::check {

std::string glslTypeName(unsigned type);

/// Whether a uniform's name says it belongs to a light (pos, foc, light, llum, luz, amb).
bool lightLikeName(const std::string& name);
/// Whether a uniform llum does not map looks like a light position: a vec3 or vec4 (not an
/// array) with a light-like name, no hint of a colour or a direction (col, amb, int, dir), and
/// not the observer's (observerLike).
bool positionLike(const ActiveVariable& v);
/// Whether a uniform llum does not map looks like the observer's position: a vec3 or vec4
/// (not an array) with obs, cam or eye in its name.
bool observerLike(const ActiveVariable& v);

/// A scene chosen so that one common mistake shows.
struct Probe {
    std::string id;
    std::string purpose;
    Scene scene;
    bool ownLight = false; ///< needs its own light position (skipped when the shader fixes it)
    std::string skip;      ///< why it cannot run, set by fitFixed
    /// Set by fitFixed when the student's program timed out drawing its calibration quads:
    /// the probes are not drawn (each Timeout with this reason), no second wait for a loop.
    std::string timedOut;
    /// Set by fitFixed when the lights are the program's own constants (several may be):
    /// the probe draws as many lights as the program has.
    bool programLights = false;
    /// Where the probe's feature lives, compared there too (a tight highlight is under 1% of
    /// the image: the whole image's tolerance would let it go missing).
    enum class Feature { None, Specular, Ambient } feature = Feature::None;
};

/// The probe scenes (docs/check.md), `size` x `size` pixels each.
std::vector<Probe> makeProbes(int size);

struct ProgramSource;

/// Reads back what the shader fixes where the interface has no uniform (the ambient light,
/// the light colour, the light position: rendering calibration quads and fitting) and sets
/// it in the probes' scenes, with a note in the report; probes that cannot run get `skip`.
void fitFixed(const ProgramSource& student, const Interface& roles, const CheckOptions& options,
              std::vector<Probe>& probes, CheckReport& report);

struct ProgramSource;
/// The lights the program fixes in its text (ProgramConstants.cpp): constants (a `const`, or a
/// global initialised with a constant and never assigned) that reach a statement, by name: a
/// position (pos, foc, light, llum, luz; not col, amb, dir), a light's colour (col with foc,
/// light, llum or luz; intens; If...), the ambient light (amb, not mat or ka; Ia). A position read
/// beside the view matrix is in SCA, otherwise in SCO.
struct ProgramLights {
    struct Position {
        glm::vec3 value;
        bool world = false;
        std::string file;      ///< "vertex" / "fragment": where it is used
        int line = 0;          ///< the first statement that reads it (beside view, if any)
        std::string statement; ///< that statement's text
    };
    std::vector<Position> positions; ///< in declaration order, an array's elements each
    std::vector<glm::vec3> colours;  ///< one for all, or one per position; empty: none found
    std::optional<glm::vec3> ambient;
    std::vector<std::string> positionText; ///< "posFocus (frag:16, in SCA)", for the notes
    std::string colourText, ambientText;
};
ProgramLights programLights(const ProgramSource& student, const Interface& roles);
/// The program specialised for llum's probes: an extra light's colour that is a constant
/// (where llum sets the first light's colour, If, and position) replaced by zero in the
/// source, on the same lines. Returns a note for each.
std::vector<std::string> specialiseConstantLights(ProgramSource& student, const Interface& roles);

/// A new folder of the temporary directory, `PREFIX-XXXXXX` (mkdtemp: no existing folder is
/// taken or removed); throws IoError.
std::filesystem::path makeTempDir(const std::string& prefix);
/// makeTempDir's folder, removed with everything in it when this goes.
class TempDir {
  public:
    explicit TempDir(const std::string& prefix);
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

/// A copy of a pair's two texts in a makeTempDir folder of its own, for a process of its own to
/// read (a file saved again meanwhile does not mix in).
struct ShaderPair;
struct PairCopy {
    std::filesystem::path dir, vertex, fragment; ///< dir: the caller removes it
};
PairCopy copyPair(const std::string& prefix, const ShaderPair& pair);

/// An exercise file's `rubric` (Rubric.cpp): `text` its JSON, `where` "FILE: rubric" for the
/// UsageError that names a bad key or value.
Rubric readRubric(const std::string& text, const std::string& where);

/// A student's source as its lines (line n is element n - 1; no line ending kept;
/// TraceReport.cpp).
std::vector<std::string> sourceLines(const std::string& text);

// ---- the student's text where it lands (Hostile.cpp) ----

/// Invalid UTF-8 as U+FFFD.
std::string validUtf8(const std::string& s);
/// One CSV field (RFC 4180: quoted when it has a comma, a quote, CR or LF, which stay inside
/// the quotes), printable, and with a `'` before a leading = + - @ tab or CR (OWASP: no cell a
/// spreadsheet evaluates).
std::string csvField(const std::string& s);
/// printable, with < > & " ' escaped.
std::string htmlText(const std::string& s);
/// Every byte but letters, digits and - . _ ~ / percent-encoded (then htmlText for an href).
std::string urlPath(const std::string& s);
/// A folder name made of letters, digits, - _ . only (at most 64 of the name's bytes, not
/// starting with . or -), unique among `taken` ignoring case (a -2, -3 ... added); taken gains it.
std::string safeName(const std::string& name, std::set<std::string>& taken);

/// One entry of a batch's folder as the walk found it: a submission to check, or a row whose
/// error is already known (a symbolic link not followed, a loop, a FIFO, an unreadable entry).
struct BatchFound {
    std::string name;
    std::filesystem::path path;
    std::string error;
    /// Moodle's flat download ("download in folders" off): the files of one prefix, each
    /// by its name after the prefix; empty for a folder.
    std::vector<std::pair<std::string, std::filesystem::path>> files;
};
/// The submissions in `dir`, by name: its folders, the regular files with one Moodle prefix
/// (`<name>_<id>_assignsubmission_file_<file>`) as one submission, and a row for each entry
/// that is neither a folder nor a regular file (other plain files are left alone); `out` (when it
/// exists) is skipped. Follows no symbolic link unless `follow`; throws IoError only when `dir`
/// cannot be opened.
std::vector<BatchFound> walkBatchFolder(const std::filesystem::path& dir, bool follow,
                                        const std::filesystem::path& out);

// ---- interruption, limits, the budget (Hostile.cpp) ----

/// The address space a child that compiles or draws the student's program may have
/// (2 GiB; LLUM_CHECK_MEMORY_MB sets another); 0 under AddressSanitizer, which needs more.
std::uint64_t childMemoryLimit();
std::string memoryText(); ///< "2 GiB"
/// The time one submission may take in all (its children's time; llum's own reference renders
/// pause it). While one lives on a thread, runInChildren stops a student's child when it runs
/// out and throws BudgetExceeded.
class Budget {
  public:
    explicit Budget(double seconds); ///< 0 or less: none
    ~Budget();
    Budget(const Budget&) = delete;
    Budget& operator=(const Budget&) = delete;
    static Budget* active(); ///< the innermost on this thread, or null
    double seconds() const { return seconds_; }
    double left() const;
    void extend(std::chrono::steady_clock::duration d);

  private:
    double seconds_;
    std::chrono::steady_clock::time_point deadline_;
    Budget* outer_;
};
/// While it lives, the budget's clock stands still (llum's own renders).
class BudgetPause {
  public:
    BudgetPause();
    ~BudgetPause();

  private:
    std::chrono::steady_clock::time_point start_;
};
class BudgetExceeded : public Error {
  public:
    explicit BudgetExceeded(double seconds);
};

/// One of llum's programs: the reference (mutation empty) or a known mistake, per vertex
/// or per fragment.
struct Variant {
    std::string name; ///< "per-fragment", "per-vertex + normal-matrix", ...
    bool perVertex = false;
    std::string mutation; ///< a diagnosis id, or empty for the reference ("a + b" for several)
    std::string define;   ///< MUT_... of shaders/check/check_lighting.glsl, space-separated
    std::string text;     ///< what the report says when this mistake is the nearest
    /// The mistakes it is made of: one, or a few that real pairs have together.
    std::vector<std::string> ids, texts;
};

/// The variants that apply to an interface with `lightSlots` lights.
std::vector<Variant> makeVariants(int lightSlots);
/// `base` with one more of llum's mistakes each: every mutation not in it that can be made
/// together with its own (not two ways of one thing: two light transforms, no ambient and
/// ambient per light, ...), at its stage. None for the reference itself (its extensions are
/// makeVariants' single mistakes). The search that peels mistakes one at a time uses it.
std::vector<Variant> extendVariant(const Variant& base, int lightSlots);
ProgramSource variantSource(const Variant& v, LightSpace space);

/// What became of one image rendered in a child process.
struct ChildImage {
    ProbeStatus status = ProbeStatus::Pass; ///< Pass: rendered; Timeout or Crashed otherwise
    std::string reason;
    Image image;
};

/// Renders `count` images in child processes: each child makes its own EGL context, runs
/// `setup` once (compiling), then `draw(i)` for i = first, first + 1, ...; a child that
/// outlives `timeoutSeconds` on one image is killed and the next child goes on after it.
/// `setup` may return an error text (a compile error), then nothing is drawn.
struct ChildJob {
    int count = 0;
    std::function<std::string()> setup;
    std::function<Image(int)> draw;
    /// Optional: text the child sends back after setup (the active variables).
    std::function<std::string()> describe;
    /// After this many images timed out the rest are not drawn (each is Timeout, "not drawn");
    /// 0: every image gets its own time limit. A student program that loops on every probe
    /// would otherwise cost a whole limit per probe.
    int maxTimeouts = 0;
    /// llum's own programs (the reference, its variants): no CPU limit, and not counted in
    /// the submission's Budget.
    bool own = false;
};
struct ChildOutcome {
    std::string setupError;
    std::string description; ///< what `describe` returned
    bool setupTimedOut = false;
    std::vector<ChildImage> images;
};
ChildOutcome runInChildren(const ChildJob& job, double timeoutSeconds);

#ifdef __EMSCRIPTEN__
/// The page's (PageJobs.cpp): the student's program as WebGL2 compiles it (GLSL ES
/// 3.00; a piece already in it is left alone), and a driver's log of that with the lines of
/// `source`, the student's own.
ProgramSource pageSource(const ProgramSource& source);
std::string pageLog(const std::string& log, const ProgramSource& source);
#endif

/// Reads the program's active variables in a child process. Returns the compile or link
/// error in `error` instead.
struct Introspection {
    std::string error;
    bool timedOut = false;
    std::vector<ActiveVariable> attributes, uniforms;
};
Introspection introspect(const ProgramSource& source, double timeoutSeconds);

/// Whether a statement reading the light's position uniform runs under the values llum gives
/// the switch uniforms (each simple condition on one holds): false where a branch fixes its
/// own light (`if (mode == 1) posF = vec3(0)`). True where the program cannot be read.
bool lightReadUnderValues(const Interface& interface, const std::string& vertexSource,
                          const std::string& fragmentSource);
/// One side of a switch uniform's conditions (findSwitches): a value that takes it.
struct SwitchBranch {
    double value = 0.0;
    std::string text;     ///< "modeLlum = 0", "modeLlum ≠ 0", "usaCamera = true"
    bool current = false; ///< the value the check itself runs with
};
struct Switch {
    std::string name;
    std::vector<SwitchBranch> branches; ///< one value per distinct side, two or more
};
/// The switches between lights: the scalar uniforms (int, uint, bool, float) that llum gives a
/// neutral or chosen value (not --set) and the program compares with a constant (`mode == 0`,
/// `k > 0.5`, `on`) on the way to a statement that reads the light's position: each side of
/// their conditions with one value that takes it.
std::vector<Switch> findSwitches(const Interface& interface, const std::string& vertexSource,
                                 const std::string& fragmentSource);

/// The program read and traced in a child process (a loop or a crash costs only it): the
/// stage from the data flow, and each mistake its values show at the trace probe's pixels,
/// with its line (ProgramJudge.cpp).
/// What the probes fixed where the program has no uniform for it (a constant or computed
/// light, read from the program or fitted to its images): the trace probe draws the same.
struct TraceFixed {
    bool light = false; ///< the light's position is the program's own (a point light)
    bool world = true;  ///< `position` in SCA; otherwise in SCO (a camera light)
    glm::vec3 position{0.0f};
    bool colour = false; ///< the light's colour is the program's own
    glm::vec3 color{0.0f};
    bool ambient = false; ///< Ia is the program's own
    glm::vec3 ambientValue{0.0f};
    /// The statements ("vertex"/"fragment", line) of the lights this reading does not judge
    /// (switched off: judged in readings of their own): their values name nothing here.
    std::set<std::pair<std::string, int>> otherLines;
};
ProgramReading readProgram(const ProgramSource& student, const Interface& roles,
                           const CheckOptions& options, const TraceFixed& fixed = {});

/// A light beside the one llum maps whose colour the check switched off (EachLight.cpp).
struct ExtraLight {
    std::string colour;   ///< its colour uniform
    std::string position; ///< its position uniform; empty: none (the light is at the camera)
    LightSpace space = LightSpace::World; ///< the space it is judged in
    std::string why;                      ///< how that space was chosen
    bool camera = false;                  ///< no position uniform: judged at the eye
    bool judged = true; ///< false: no position found and nothing says it is a camera light
};
/// The lights switched off beside posFocus/If (a vec3 colour uniform at 0 that is not --set),
/// each with its position uniform (the light-like leftover whose name, once pos/col is cut
/// off, is the colour's; or the only one) and its space: the name's SCO/SCA, else the
/// exercise's next light's kind, else SCA; with no position uniform a camera light.
std::vector<ExtraLight> extraLights(const Interface& roles, const CheckOptions& options);
/// The statements (file, line) the uniforms `others` reach and `judged` do not.
std::set<std::pair<std::string, int>> otherLightLines(const std::string& vertexSource,
                                                      const std::string& fragmentSource,
                                                      const std::vector<std::string>& judged,
                                                      const std::vector<std::string>& others);
/// The uniforms of the light llum maps (If, posFocus).
std::vector<std::string> lightUniforms(const Interface& roles);
/// Each extra light read on its own (its colour as If, the first light's at 0); the mistakes
/// of its own (none the first light's reading names at that line) added to report.program's
/// diagnoses, "the light NAME: " before each, and a note per light.
void judgeExtraLights(const ProgramSource& student, const std::vector<ExtraLight>& extras,
                      const CheckOptions& options, const TraceFixed& mainFixed,
                      CheckReport& report);

/// Distance of the student's images to each variant's, and the diagnoses it supports.
struct Nearest {
    const Variant* best = nullptr;
    double distance = 0.0; ///< best's mean channel difference from the student, 0..255
    std::vector<Diagnosis> diagnoses;
};
/// The mean per-channel difference (0..255) over the probes both have (an empty image: a
/// probe not run); infinite when they have none.
double imagesDistance(const std::vector<Image>& a, const std::vector<Image>& b);
/// studentImages[p] may be empty (probe not run); variantImages[v][p] likewise.
Nearest diagnose(const std::vector<Variant>& variants,
                 const std::vector<std::vector<Image>>& variantImages,
                 const std::vector<Image>& studentImages);

} // namespace llum::check

#pragma once

// The student's values at one pixel (`llum explain --shaders`, docs/trace.md), computed by
// instrumented copies of the student's own program on the current context's driver, never by
// an interpreter. The traced final colour is checked against the pixel the uninstrumented
// program draws, bit for bit in float and byte for byte in the 8-bit image.
#include "llum/check/Check.h"
#include "llum/core/Scene.h"
#include "llum/check/StudentProgram.h"
#include "llum/glsl/Instrument.h"
#include "llum/glsl/Reading.h"

#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace llum::check {

/// One value one execution of a site produced.
struct TracedValue {
    int site = 0;
    int statement = -1; ///< -1: an input taken at main's start
    int variable = -1;  ///< -1: a returned value
    int iteration = 0;  ///< the site's execution, from 0 (a loop's iteration, a call's repeat)
    int line = 0;       ///< the statement's line (an input's declaration)
    std::string name;   ///< the variable, or "return" of its function
    std::string type;   ///< "vec3", "mat4", ...
    std::vector<float> components; ///< column by column, element by element
    /// The reference's quantity it equals (explain's, at the same point), empty if none.
    std::string matches;
    double matchError = 0.0; ///< the largest component difference from it
    /// When it equals none of those: the known mistake's quantity it equals (its id in
    /// `mistake`, "light-not-in-eye-space", and what it is in `mistakeText`).
    std::string mistake, mistakeText;
    /// When it equals a reference quantity: the mistake whose quantity it equals as well (the
    /// two coincide at this point), else empty.
    std::string alsoMistake;
};

struct StageTrace {
    glsl::StageReading reading;
    std::vector<TracedValue> values; ///< in execution order
    std::vector<int> notReached;     ///< statements (traceable) that did not run
    std::vector<std::string> notes;  ///< what is not traced, and why
    int events = 0;                  ///< values taken, in vec4s
};

struct PixelTrace {
    int x = 0, y = 0;
    bool covered = false; ///< a fragment of the student's program won the pixel
    std::size_t object = 0;
    std::uint32_t triangle = 0;
    std::array<std::uint32_t, 3> vertices{};
    StageTrace fragment;
    std::array<StageTrace, 3> vertex; ///< the triangle's three corners
    /// The uninstrumented program's pixel: its float colour and its 8-bit bytes.
    glm::vec4 drawn{0.0f};
    std::array<std::uint8_t, 4> drawnBytes{};
    int outputComponents = 4; ///< of the student's colour output (vec3: 3)
    glm::vec4 traced{0.0f};   ///< the last value traced of the colour output
    bool matches = false;     ///< traced == drawn bit for bit, and its bytes the image's
    std::string mismatch;     ///< when not: what differs
    /// The first traced value on the output's way that equals none of the reference's
    /// quantities while the colour differs from the reference's (-1: none).
    int departure = -1;
    std::string departureStage; ///< "fragment" or "vertex"
    glm::vec3 reference{0.0f};  ///< the reference's colour there (explain's)
    /// The reference's colour with one mistake each, at that pixel (id, colour): no-specular,
    /// no-ambient, no-diffuse, ambient-without-ka, ambient-per-light.
    std::vector<std::pair<std::string, glm::vec3>> colourMistakes;
    /// The same per vertex (Gouraud's reference at each corner): its colour, and with one
    /// mistake each.
    std::array<glm::vec3, 3> vertexReference{};
    std::array<std::vector<std::pair<std::string, glm::vec3>>, 3> vertexColourMistakes;
    std::vector<float> normalReference; ///< the reference's unit N (SCO) at the fragment
    /// The colour as the lecture's formula gives it with the student's own L, N, v or R
    /// where those carry a known mistake (a light in SCA taken as SCO, N in model space...),
    /// and that colour with each colour mistake made too: so that a missing term or a wrong
    /// exponent under a mistake of L or N is still told (one entry per set of such mistakes).
    struct ColourFacts {
        std::string geometry; ///< the mistakes of L, N, v and R made, sorted, joined by '+'
        glm::vec3 colour{0.0f};
        std::vector<std::pair<std::string, glm::vec3>> mistakes;
        float rv = -1.0f;         ///< the first light's R.v where its N.L > 0 (else -1)
        glm::vec3 specular{0.0f}; ///< the first light's specular term there
        glm::vec3 ifKs{0.0f};     ///< the first light's If ks
    };
    /// [0]: the reference itself (geometry ""); then every set of those mistakes.
    std::vector<ColourFacts> colourFacts;
    std::array<std::vector<ColourFacts>, 3> vertexColourFacts; ///< the same at each corner
    double seconds = 0.0; ///< the trace's own time (compiled already)
};

/// One variable's value at every pixel (`llum render --shaders ... --watch NAME[@LINE]`).
struct WatchImage {
    Image image;         ///< the false colour: a vector as (v + 1) / 2, a scalar on a ramp
    std::string what;    ///< "L (vec3), frag:47" or "NdotL (float), every assignment"
    bool vector = false; ///< 2 to 4 components (else a scalar)
    float low = 0.0f, high = 0.0f; ///< a scalar's range over the covered pixels
    std::size_t covered = 0;       ///< pixels the program drew
    std::vector<glm::vec4> values; ///< the raw values, row 0 at the top (NaN: not drawn)
    /// The reference's quantity the variable equals (at the covered pixel nearest the
    /// centre), over the image by llum's own pipeline, in the same false colour; empty when it
    /// equals none. Sampled on a grid of at most 64 x 64 cells.
    std::string referenceName;
    Image reference;
    /// The image, and the reference's beside it when there is one.
    Image sideBySide() const;
};

/// The student's pair compiled, bound as llum check binds it, with its two instrumented
/// copies; traces pixels on the current context.
class Tracer {
  public:
    /// Throws GlError when the pair does not compile or link (the student's own error).
    Tracer(const ShaderPair& pair, const CheckOptions& options);
    ~Tracer();
    Tracer(const Tracer&) = delete;
    Tracer& operator=(const Tracer&) = delete;

    const Interface& interface() const;
    const glsl::StageReading& fragmentReading() const;
    const glsl::StageReading& vertexReading() const;
    /// The pixel (x, y), row 0 at the top. Throws UsageError outside the image.
    PixelTrace trace(const Scene& scene, int x, int y);
    /// The uninstrumented program's image of the scene (the same binding).
    Image render(const Scene& scene);
    /// The fragment stage's variable `name` at every pixel: its value where the stage ends
    /// (the last assignment that ran), or with `line` > 0 the value the statement at that
    /// line left. Throws UsageError naming the variables there are when none is `name`.
    /// `reference` false: not the reference's quantity beside it (the viewer shows the
    /// variable alone, and llum's pipeline over the image costs more than the watch).
    WatchImage watch(const Scene& scene, const std::string& name, int line = 0,
                     bool reference = true);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// One pixel traced on an OpenGL context made for it (EGL, headless): `llum explain
/// --shaders`. Throws GlError when the pair does not compile or link.
PixelTrace tracePixel(const ShaderPair& pair, const CheckOptions& options, const Scene& scene,
                      int x, int y);

/// `NAME[@LINE]` of --watch, on a context made for it; and the pair's own image.
WatchImage watchVariable(const ShaderPair& pair, const CheckOptions& options, const Scene& scene,
                         const std::string& spec, bool reference = true);
Image renderStudent(const ShaderPair& pair, const CheckOptions& options, const Scene& scene);

/// The trace as a student reads it: each stage's source line by line, each executed line
/// followed by its values and the reference quantity each equals; the departure marked;
/// then whether it matches the drawn pixel.
std::string traceText(const PixelTrace& trace, const ShaderPair& pair);
/// The same as one JSON object.
std::string traceJson(const PixelTrace& trace, const ShaderPair& pair);

} // namespace llum::check

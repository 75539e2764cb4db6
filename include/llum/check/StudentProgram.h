#pragma once

// The student's own program outside llum check's probes: drawn on the caller's context
// through llum check's interface mapping (for the viewer's "yours" view, in a process of its
// own: llum/check/StudentServer.h), and tried first in a process of its own so that a program that
// hangs or crashes the driver costs only that.
#include "llum/check/Check.h"
#include "llum/core/Image.h"
#include "llum/core/Scene.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace llum::io {
class Subprocess;
}

namespace llum::check {

/// A shader file read as llum check reads it, as UTF-8 text (a file that is not UTF-8 is read
/// as Latin-1). Throws IoError with one line naming the file when it is missing, a folder,
/// empty, binary or too big for a shader, not a regular file (a FIFO, a device: opened without
/// blocking, checked with fstat, never read), or, unless `followSymlinks`, a symbolic link.
/// At most the limit and one byte are read, whatever the file says its size is.
std::string readShaderFile(const std::filesystem::path& path, bool followSymlinks = true);

/// A pair's two stages, each with the name its errors give it (the path as given).
struct ShaderPair {
    std::string vertexName, vertexText, fragmentName, fragmentText;
};

/// Whether the text writes gl_Position (`gl_Position =`, `gl_Position.xy =`), comments aside.
bool writesPosition(const std::string& text);

/// One line when the texts say the files were given the wrong way round: the "fragment" file
/// writes gl_Position (and the "vertex" one a fragment output, or no gl_Position), or the
/// "vertex" file uses a fragment-only built-in (gl_FragColor, discard...) and never writes
/// gl_Position; it names the files and the order to give them in. Empty when they do not say.
std::string swappedPairMessage(const ShaderPair& pair);

/// Reads both files (readShaderFile) and throws IoError with swappedPairMessage's line when
/// they were given the wrong way round: what llum check refuses before it compiles anything.
void refuseSwappedPair(const std::filesystem::path& vertexFile,
                       const std::filesystem::path& fragmentFile, bool followSymlinks);

/// Reads both files (readShaderFile) and refuses, with one IoError line, a pair given the
/// wrong way round (swappedPairMessage) or a vertex file that never writes gl_Position.
ShaderPair readShaderPair(const std::filesystem::path& vertexFile,
                          const std::filesystem::path& fragmentFile);

/// The light space llum check uses for an interface: --light-space when given, else the
/// light position's name's hint (posFocusSCO: eye), else options.lightSpace.
LightSpace lightSpaceFor(const Interface& roles, const CheckOptions& options);

/// The driver's error for a panel: its log's lines (FILE:LINE: ...) without the numbered
/// source, each followed by the source line it points at ("    13 | uniform vec3 If").
std::string compileErrorSummary(const std::string& error, const ShaderPair& pair);

/// The student's program on the current context, bound as llum check binds it (Interface,
/// the neutral values, --names, --set): any scene drawn as a probe is drawn.
class StudentProgram {
  public:
    /// Compiles and links; throws GlError (the log as FILE:LINE, then the numbered source).
    StudentProgram(const ShaderPair& pair, const CheckOptions& options);
    ~StudentProgram();
    StudentProgram(const StudentProgram&) = delete;
    StudentProgram& operator=(const StudentProgram&) = delete;

    const Interface& interface() const;
    LightSpace lightSpace() const;
    /// The scene at scene.image's size, row 0 at the top. `geometryVersion` (not 0): the
    /// caller's promise that the meshes are those of the last render with that number (only
    /// transforms, camera, lights or size changed), so they are not uploaded again; the back
    /// faces that cannot be seen are then left out where that changes no pixel (as
    /// GlRenderer's exact culling does, once the program's gl_Position is found to be the
    /// camera's projection of each vertex in that view; docs/viewer.md).
    Image render(const Scene& scene, std::uint64_t geometryVersion = 0);
    /// The triangles the last render drew.
    std::size_t drawnTriangles() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// llum check's probe scenes (docs/check.md), (id, scene) at size x size: what its verdict
/// is about, to look at in the viewer.
std::vector<std::pair<std::string, Scene>> probeScenes(int size);

/// `llum-student --trial SIZE`: draws llum check's first probe at SIZE x SIZE with the pair,
/// on a context made in this process (a process of its own: a loop here hangs only it).
/// Returns the error, empty when it drew.
std::string trialRenderHere(const ShaderPair& pair, const CheckOptions& options, int size);

/// A new version of a pair drawn once by `llum-student --trial` in a process of its own before
/// the caller draws it on its own context: one that loops or crashes the driver there never
/// reaches the caller. The texts are copied, so a file saved again meanwhile does not mix in.
class TrialRender {
  public:
    enum class State { Running, Rendered, Failed, TimedOut };

    /// Drawn as `options` say (their names, set values and light space); throws Error when
    /// the helper cannot start.
    TrialRender(const ShaderPair& pair, const CheckOptions& options, int size);
    ~TrialRender();
    TrialRender(const TrialRender&) = delete;
    TrialRender& operator=(const TrialRender&) = delete;

    /// Never blocks; a trial that has computed longer than `timeoutSeconds` of CPU time (or run
    /// STUDENT_WALL_SECONDS of the clock) is killed (TimedOut).
    State poll(double timeoutSeconds);
    /// Failed or TimedOut: why, in one line.
    const std::string& error() const { return error_; }
    double seconds() const; ///< since it started

  private:
    std::filesystem::path dir_;
    std::unique_ptr<io::Subprocess> process_;
    State state_ = State::Running;
    std::string error_;
};

} // namespace llum::check

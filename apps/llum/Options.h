#pragma once

#include "llum/core/Image.h"
#include "llum/core/Scene.h"
#include "llum/io/Progress.h"
#include "llum/io/Watchdog.h"
#include "llum/scene/SceneLoader.h"
#ifdef LLUM_HAS_GL
#include "llum/check/StudentProgram.h"
#endif

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace llum::cli {

using io::Progress;
using io::Watchdog;

/// The options every rendering command shares; given ones override the scene file.
struct ImageOptions {
    std::optional<std::string> shading;
    std::optional<int> width, height, samples;

    void add(CLI::App& cmd);
    /// Applies the given options to the scene; throws UsageError for values out of range.
    void apply(Scene& scene) const;
};

/// How two images are compared (`compare`, `render --reference`).
struct CompareOptions {
    int maxDiff = 2;            ///< per-channel threshold, 0..255
    double maxFraction = 0.001; ///< fraction of pixels allowed over it
    std::string diff;           ///< heat map to write; empty: none
    bool legend = false;        ///< the heat map with its legend below it (`llum compare`)

    void add(CLI::App& cmd);
    /// Compares, prints the figures on stdout, writes the heat map if asked; returns the exit
    /// status (0 pass, 1 fail). Throws Error when the sizes differ.
    int run(const Image& actual, const Image& reference, const std::string& what) const;
};

/// `--view AZIMUTH,ELEVATION[,DISTANCE]` and `--up x|y|z|auto`: where the camera looks from
/// (docs/model.md).
struct ViewArgs {
    std::optional<std::string> view, up;

    void add(CLI::App& cmd);
    /// Throws UsageError for a malformed value.
    void into(LoadOptions& options) const;
    LoadOptions options() const {
        LoadOptions o;
        into(o);
        return o;
    }
};

/// `--normals` and `--two-sided`: how the input's geometry is read (SPEC §4), and ViewArgs.
struct LoadArgs {
    std::optional<std::string> normals;
    bool twoSided = false;
    ViewArgs camera;

    void add(CLI::App& cmd);
    LoadOptions options() const;
};

/// The library's loadInput (a scene file, or a model alone framed: SPEC §4), then the scene's
/// notes on stderr (`llum: note: ...`), clearing `progress`'s line first.
Scene readInput(const std::string& path, const LoadOptions& options = {},
                Progress* progress = nullptr);

#ifdef LLUM_HAS_GL
/// `--shaders VERT FRAG` and `--set NAME=VALUE...` of render and explain: the student's pair,
/// bound as llum check binds it.
struct StudentArgs {
    std::vector<std::string> shaders, set;
    std::string names;    ///< --names FILE: roles to the pair's names, as `llum check` takes them
    double budget = 20.0; ///< --budget: seconds the pair's draws may take in all

    void add(CLI::App& cmd, const char* what);
    bool given() const { return !shaders.empty(); }
    check::ShaderPair pair() const;
    check::CheckOptions options() const;
};
#endif

} // namespace llum::cli

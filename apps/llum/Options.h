#pragma once

#include "llum/Scene.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace llum::cli {

/// The options every rendering command shares; given ones override the scene file.
struct ImageOptions {
    std::optional<std::string> shading;
    std::optional<int> width, height, samples;

    void add(CLI::App& cmd);
    /// Applies the given options to the scene; throws UsageError for values out of range.
    void apply(Scene& scene) const;
};

/// Loads a scene file, or frames a model alone (SPEC §4).
Scene loadInput(const std::string& path);

} // namespace llum::cli

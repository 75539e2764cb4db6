#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace llum::cli {

/// Each subcommand registers its options on `app` and sets `run` to the action to take
/// when it is the one given. An action returns the exit status.
using Action = std::function<int()>;

void addRenderCommand(CLI::App& app, Action& run);
void addNormalsCommand(CLI::App& app, Action& run);
void addCompareCommand(CLI::App& app, Action& run);
void addExplainCommand(CLI::App& app, Action& run);
#ifdef LLUM_HAS_GL
void addBenchCommand(CLI::App& app, Action& run);
void addDemoCommand(CLI::App& app, Action& run);
void addFiguresCommand(CLI::App& app, Action& run);
void addExperimentCommand(CLI::App& app, Action& run);
void addCheckCommand(CLI::App& app, Action& run);
#endif
#ifdef LLUM_HAS_VIEWER
void addViewCommand(CLI::App& app, Action& run);
#endif

} // namespace llum::cli

#pragma once
// The process-wide guards of the whet command (issue 11): --max-triangles and
// --max-memory on the main program (they apply to every subcommand: whet
// --max-triangles 1000000 recover in.ply -o out.ply), and the SIGINT/SIGTERM handler
// that removes temporary outputs (io/signal_cleanup.h). See docs/hardening.md.
#include <CLI/CLI.hpp>

namespace whet::app {

/// Adds --max-triangles N and --max-memory MIB to `app`; they set
/// whet::resource_limits() (io/resource_limits.h) before any subcommand runs.
void add_resource_options(CLI::App& app);

/// Installs the signal cleanup (whet::install_signal_cleanup()).
void install_signal_guards();

}  // namespace whet::app

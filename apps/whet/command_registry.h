#pragma once
// Each subcommand lives in its own cmd_NAME.cpp and registers itself at static-init time:
//
//   static const bool registered = whet::app::register_command(
//       "info", [](CLI::App& root) { auto* sub = root.add_subcommand("info", "..."); ... });
//
// The adder declares options and sets sub->callback(). A callback reports failure by
// throwing (whet::IoError, whet::InvalidInput, ... -> exit 1, CLI::Error -> exit 2) or by
// throwing whet::app::ExitCode{n}. main.cpp adds the commands in name order.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>

namespace whet::app {

using CommandAdder = std::function<void(CLI::App& root)>;

/// Registers a subcommand; returns true so it can initialise a static.
bool register_command(const std::string& name, CommandAdder adder);

/// Thrown by a command callback to end with a specific exit code after it has already
/// printed what it wants (e.g. `compare` exiting 1 when a check fails).
struct ExitCode {
  int code = 1;
};

}  // namespace whet::app

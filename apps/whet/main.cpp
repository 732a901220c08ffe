// whet: the command-line front end. Thin by design: subcommands (cmd_*.cpp) parse their
// arguments and call the libraries; this file only dispatches and maps errors to exit
// codes (0 success, 1 the job failed, 2 bad usage), sets the resource limits and removes
// temporary outputs on SIGINT/SIGTERM (apps/whet/resource_guards.h).
#include <iostream>
#include <map>

#include "apps/whet/command_registry.h"
#include "apps/whet/resource_guards.h"
#include "kernel/errors.h"

namespace whet::app {
namespace {
std::map<std::string, CommandAdder>& registry() {
  static std::map<std::string, CommandAdder> commands;
  return commands;
}
}  // namespace

bool register_command(const std::string& name, CommandAdder adder) {
  registry()[name] = std::move(adder);
  return true;
}
}  // namespace whet::app

int main(int argc, char** argv) {
  CLI::App app{"whet — recover sharp edges on feature-insensitive sampled meshes"};
  app.set_version_flag("--version", std::string("whet ") + WHET_VERSION);
  app.require_subcommand(1);
  whet::app::add_resource_options(app);
  whet::app::install_signal_guards();
  for (auto& [name, adder] : whet::app::registry()) adder(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const whet::app::ExitCode& e) {
    return e.code;
  } catch (const whet::IoError& e) {
    std::cerr << "whet: error: " << e.what() << '\n';
    return 1;
  } catch (const whet::InvalidInput& e) {
    std::cerr << "whet: error: invalid input: " << e.what() << '\n';
    return 1;
  } catch (const whet::TopologyError& e) {
    std::cerr << "whet: error: topology: " << e.what() << '\n';
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "whet: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "whet: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

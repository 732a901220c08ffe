#include "apps/whet/resource_guards.h"

#include <cstdint>

#include "apps/whet/cli_common.h"
#include "io/resource_limits.h"
#include "io/signal_cleanup.h"

namespace whet::app {

void add_resource_options(CLI::App& app) {
  auto& limits = whet::resource_limits();
  app.add_option_function<std::uint64_t>(
         "--max-triangles", [&limits](std::uint64_t n) { limits.max_triangles = n; },
         "Refuse inputs with more triangles than this (default 50000000)")
      ->check(kPositive);
  app.add_option_function<std::uint64_t>(
         "--max-memory", [&limits](std::uint64_t mib) { limits.max_memory_bytes = mib << 20; },
         "Memory a job may need, MiB (default: what the machine has available); an input "
         "estimated to need more is refused with a clear error")
      ->check(kPositive);
}

void install_signal_guards() { whet::install_signal_cleanup(); }

}  // namespace whet::app

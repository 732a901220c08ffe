#include "io/resource_limits.h"

#include <fstream>
#include <sstream>

#include "kernel/errors.h"

namespace whet {

namespace {

std::uint64_t mem_available_meminfo() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return 0;
}

std::uint64_t cgroup_limit() {
  for (const char* f : {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(f);
    std::string text;
    if (in >> text && text != "max") {
      try {
        return std::stoull(text);
      } catch (const std::exception&) {
      }
    }
  }
  return 0;
}

std::string mib(std::uint64_t bytes) {
  if (bytes < (1u << 20)) return std::to_string((bytes + 1023) >> 10) + " KiB";
  return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

void check_memory(std::uint64_t need, const std::string& what, const std::string& file, std::int64_t line) {
  const ResourceLimits& l = resource_limits();
  const std::uint64_t budget = l.max_memory_bytes ? l.max_memory_bytes : available_memory_bytes();
  if (budget == 0 || need <= budget) return;
  throw IoError(file, line,
                what + " needs about " + mib(need) + " of memory, " +
                    (l.max_memory_bytes ? "the limit is " + mib(budget) + " (--max-memory)"
                                        : mib(budget) + " available (raise with --max-memory MiB)"));
}

}  // namespace

ResourceLimits& resource_limits() {
  static ResourceLimits limits;
  return limits;
}

std::uint64_t available_memory_bytes() {
  const std::uint64_t a = mem_available_meminfo(), c = cgroup_limit();
  if (a == 0) return c;
  return c && c < a ? c : a;
}

void check_triangle_budget(std::uint64_t triangles, const std::string& file, std::int64_t line) {
  const ResourceLimits& l = resource_limits();
  if (triangles > l.max_triangles)
    throw IoError(file, line,
                  std::to_string(triangles) + " triangles is more than the limit of " +
                      std::to_string(l.max_triangles) + " triangles (--max-triangles)");
  check_memory(triangles * l.bytes_per_triangle, "a model of " + std::to_string(triangles) + " triangles",
               file, line);
}

void check_file_budget(const std::filesystem::path& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec) return;  // the caller's open() reports a missing or unreadable file
  if (st.type() == std::filesystem::file_type::character || st.type() == std::filesystem::file_type::block)
    throw IoError(path.string(), 0, "is a device, expected a file");
  if (st.type() != std::filesystem::file_type::regular) return;  // a pipe: size unknown
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) check_memory(size, "reading " + std::to_string(size) + " bytes", path.string(), 0);
}

void check_volume_budget(std::uint64_t nodes, const std::string& file) {
  check_memory(nodes * resource_limits().bytes_per_volume_node,
               "a volume of " + std::to_string(nodes) + " nodes", file, 0);
}

}  // namespace whet

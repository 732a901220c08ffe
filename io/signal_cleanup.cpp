#include "io/signal_cleanup.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace whet {

namespace {

constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 4096;
// Slot states: 0 free, 1 being written or released, 2 live (path valid).
std::atomic<int> g_state[kSlots];
char g_path[kSlots][kPathMax];

extern "C" void whet_cleanup_signal_handler(int sig) {
  remove_registered_temporaries();
  const char* msg = sig == SIGINT ? "whet: interrupted (SIGINT), temporary outputs removed\n"
                                  : "whet: terminated (SIGTERM), temporary outputs removed\n";
  [[maybe_unused]] const auto n = ::write(2, msg, std::strlen(msg));
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

int register_temporary(const char* path) {
  const std::size_t len = std::strlen(path);
  if (len >= kPathMax) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = 0;
    if (g_state[i].compare_exchange_strong(expected, 1)) {
      std::memcpy(g_path[i], path, len + 1);
      g_state[i].store(2);
      return i;
    }
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot < 0 || slot >= kSlots) return;
  g_state[slot].store(1);
  g_path[slot][0] = '\0';
  g_state[slot].store(0);
}

std::size_t remove_registered_temporaries() {
  std::size_t n = 0;
  for (int i = 0; i < kSlots; ++i)
    if (g_state[i].load() == 2 && ::unlink(g_path[i]) == 0) ++n;
  return n;
}

std::size_t registered_temporaries() {
  std::size_t n = 0;
  for (int i = 0; i < kSlots; ++i) n += g_state[i].load() == 2;
  return n;
}

void install_signal_cleanup() {
  struct sigaction sa {};
  sa.sa_handler = whet_cleanup_signal_handler;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace whet

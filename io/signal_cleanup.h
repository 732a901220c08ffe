#pragma once
// Removing temporary output files when the process is killed by SIGINT or SIGTERM.
// AtomicFile (io/atomic_file.h) registers each live temporary here; the handler that
// install_signal_cleanup() sets unlinks every registered temporary (async-signal-safe:
// fixed slots, unlink(2), no allocation), prints one line and re-raises the signal with
// its default action, so the exit status still says "killed by SIGINT/SIGTERM" (130 /
// 143 in a shell) and no partial or temporary output is left behind.
#include <cstddef>

namespace whet {

/// Registers a temporary file path (copied into a fixed slot); returns the slot, or -1
/// when every slot is taken (the file is then not removed on a signal; the destructor
/// of its AtomicFile still removes it on normal exit). Thread-safe.
int register_temporary(const char* path);
/// Forgets a slot from register_temporary() (-1 is ignored). Thread-safe.
void unregister_temporary(int slot);
/// Unlinks every registered temporary file; async-signal-safe. Returns how many.
std::size_t remove_registered_temporaries();
/// Number of registered temporaries (for tests).
std::size_t registered_temporaries();

/// Installs the SIGINT/SIGTERM handler described in the file comment, for the whole
/// process. Handlers installed later (e.g. StopOnSignals of `whet batch`) take over
/// while they live and restore this one afterwards.
void install_signal_cleanup();

}  // namespace whet

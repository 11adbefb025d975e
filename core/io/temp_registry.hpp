// Temporary output files registered for removal when the process is interrupted: on SIGINT,
// SIGTERM or SIGHUP every registered path is unlinked, then the signal takes its default action
// (the process ends as it would have). The handler is installed on the first registration, and
// only for a signal whose action is still the default (a GUI's or a test's own handler is kept).
// The handler is async-signal-safe: fixed slots of lock-free atomics, unlink(2), raise(3).
// SIGKILL cannot be caught: a killed process can still leave its temporaries.
#pragma once

#include <string>

namespace vizir {

/// Registers `path` for removal on interruption. At most kMaxRegisteredTemporaries at once; beyond
/// that (or for a path longer than the slot) the path is not registered and false is returned.
bool registerTemporary(const std::string& path);

/// Forgets `path` (after it was renamed into place or removed).
void unregisterTemporary(const std::string& path);

constexpr int kMaxRegisteredTemporaries = 256;

}  // namespace vizir

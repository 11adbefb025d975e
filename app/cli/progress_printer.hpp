// Progress on stderr, only when stderr is a terminal (doc/formats.md §3.1).
#pragma once

#include "core/util/progress.hpp"

namespace vizir::cli {

/// A Progress that redraws one line on a terminal, and does nothing otherwise.
Progress terminalProgress(const std::string& command);
/// Ends the progress line (call once the work is done).
void endProgress();

}  // namespace vizir::cli

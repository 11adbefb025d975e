// Progress reporting and cancellation for long computations, passed in as parameters (no
// globals): the CLI prints progress on a terminal, the GUI worker forwards it by signal. The one
// way a computation is cancelled: it sees the flag and throws Cancelled (nothing half-built is
// returned).
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>

namespace vizir {

/// Thrown by a computation that noticed its cancel flag; nothing it was building is kept.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

struct Progress {
  std::function<void(double fraction, const std::string& stage)> report;
  const std::atomic<bool>* cancel = nullptr;

  /// Throws Cancelled if the flag is set (a check between reports).
  void throwIfCancelled() const {
    if (cancel && cancel->load(std::memory_order_relaxed)) throw Cancelled();
  }

  /// Reports and throws Cancelled if the flag is set.
  void operator()(double fraction, const std::string& stage) const {
    throwIfCancelled();
    if (report) report(fraction, stage);
  }
};

}  // namespace vizir

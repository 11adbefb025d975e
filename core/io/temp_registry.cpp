#include "core/io/temp_registry.hpp"

#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>
#include <unistd.h>

namespace vizir {
namespace {

constexpr size_t kSlotPathBytes = 4096;

enum SlotState : int { kFree = 0, kFilling = 1, kRegistered = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kSlotPathBytes];
};

Slot g_slots[kMaxRegisteredTemporaries];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

extern "C" void removeTemporariesAndReraise(int sig) {
  for (Slot& s : g_slots)
    if (s.state.load() == kRegistered) ::unlink(s.path);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void installHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = removeTemporariesAndReraise;
      sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

std::mutex g_writers;  // between threads registering; the handler only reads

}  // namespace

bool registerTemporary(const std::string& path) {
  if (path.size() >= kSlotPathBytes) return false;
  installHandlers();
  const std::lock_guard<std::mutex> lock(g_writers);
  for (Slot& s : g_slots) {
    int expected = kFree;
    if (!s.state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(s.path, path.c_str(), path.size() + 1);
    s.state.store(kRegistered);
    return true;
  }
  return false;
}

void unregisterTemporary(const std::string& path) {
  const std::lock_guard<std::mutex> lock(g_writers);
  for (Slot& s : g_slots) {
    int expected = kRegistered;
    if (s.state.load() != kRegistered || path != s.path) continue;
    s.state.compare_exchange_strong(expected, kFree);
    return;
  }
}

}  // namespace vizir

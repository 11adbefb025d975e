#include "core/util/ordered_blocks.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace vizir {
namespace ordered_blocks_detail {

int threadsFor(size_t count, int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::min<size_t>(static_cast<size_t>(threads), std::max<size_t>(count, 1)));
}

size_t slotsFor(int threads) { return threads == 1 ? 1 : 2 * static_cast<size_t>(threads); }

void schedule(size_t count, int threads, const std::function<void(size_t, size_t)>& produce,
              const std::function<void(size_t)>& consume) {
  if (threads == 1) {
    for (size_t i = 0; i < count; ++i) {
      produce(i, 0);
      consume(0);
    }
    return;
  }
  // Block i is made in slot i % ring once block i - ring has been consumed. Whichever thread
  // finishes a block consumes every block ready in order, one consumer at a time.
  const size_t ring = slotsFor(threads);
  std::vector<char> ready(ring, 0);
  std::mutex m;
  std::condition_variable cv;
  size_t next = 0, consumed = 0;
  bool consuming = false;
  std::exception_ptr error;
  auto fail = [&](std::unique_lock<std::mutex>& lock) {
    if (!lock.owns_lock()) lock.lock();
    if (!error) error = std::current_exception();
    cv.notify_all();
  };
  auto work = [&] {
    for (;;) {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return error || next >= count || next < consumed + ring; });
      if (error || next >= count) return;
      const size_t i = next++;
      lock.unlock();
      try {
        produce(i, i % ring);
      } catch (...) {
        fail(lock);
        return;
      }
      lock.lock();
      ready[i % ring] = 1;
      while (!consuming && !error && consumed < count && ready[consumed % ring]) {
        consuming = true;
        const size_t c = consumed;
        lock.unlock();
        try {
          consume(c % ring);
        } catch (...) {
          fail(lock);
          consuming = false;
          return;
        }
        lock.lock();
        ready[c % ring] = 0;
        ++consumed;
        consuming = false;
        cv.notify_all();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int k = 1; k < threads; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace ordered_blocks_detail

void orderedBlocks(size_t count, int threads, const std::function<void(size_t, std::string&)>& produce,
                   const std::function<void(const std::string&)>& consume) {
  orderedBlocksOf<std::string>(
      count, threads,
      [&](size_t i, std::string& text) {
        text.clear();
        produce(i, text);
      },
      [&](const std::string& text) { consume(text); });
}

}  // namespace vizir

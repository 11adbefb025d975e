// Work made in blocks on several threads and consumed in block order: what a long input or
// output file needs to use every core while staying one sequential stream (the replay's rows,
// the telemetry CSV's samples).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace vizir {

/// Calls produce(i, text) for i = 0 .. count - 1 (text empty on entry) on `threads` threads
/// (the caller's among them; <= 0: std::thread::hardware_concurrency()) and consume(text) with
/// each block's text in the order i = 0, 1, ..., one call at a time. At most 2 x threads blocks
/// are held at once. The first exception thrown by either stops the work and is rethrown here.
void orderedBlocks(size_t count, int threads, const std::function<void(size_t, std::string&)>& produce,
                   const std::function<void(const std::string&)>& consume);

/// The same for any kind of block: produce(i, block) is given the block its slot last held
/// (default-constructed at first: reset what it needs, reuse its capacity) and consume(block)
/// takes it in order.
template <class Block, class Produce, class Consume>
void orderedBlocksOf(size_t count, int threads, Produce&& produce, Consume&& consume);

namespace ordered_blocks_detail {
/// The threads orderedBlocks uses for `count` blocks, and how many slots it fills at once.
int threadsFor(size_t count, int threads);
size_t slotsFor(int threads);
/// The scheduling alone: produce(i, slot) makes block i in slot `slot` (< slotsFor(threads)),
/// consume(slot) takes it.
void schedule(size_t count, int threads, const std::function<void(size_t, size_t)>& produce,
              const std::function<void(size_t)>& consume);
}  // namespace ordered_blocks_detail

template <class Block, class Produce, class Consume>
void orderedBlocksOf(size_t count, int threads, Produce&& produce, Consume&& consume) {
  threads = ordered_blocks_detail::threadsFor(count, threads);
  std::vector<Block> slot(ordered_blocks_detail::slotsFor(threads));
  ordered_blocks_detail::schedule(
      count, threads, [&](size_t i, size_t s) { produce(i, slot[s]); }, [&](size_t s) { consume(slot[s]); });
}

}  // namespace vizir

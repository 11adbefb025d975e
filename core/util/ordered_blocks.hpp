// Text made in blocks on several threads and consumed in block order: what a long output file
// needs to use every core while staying one sequential stream (the replay's rows).
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace vizir {

/// Calls produce(i, text) for i = 0 .. count - 1 (text empty on entry) on `threads` threads
/// (the caller's among them; <= 0: std::thread::hardware_concurrency()) and consume(text) with
/// each block's text in the order i = 0, 1, ..., one call at a time. At most 2 x threads blocks
/// are held at once. The first exception thrown by either stops the work and is rethrown here.
void orderedBlocks(size_t count, int threads, const std::function<void(size_t, std::string&)>& produce,
                   const std::function<void(const std::string&)>& consume);

}  // namespace vizir

#include "core/util/ordered_blocks.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace vizir {
namespace {

/// Block i's text: uneven amounts of work, so that blocks finish out of order on several threads.
void makeBlock(size_t i, std::string& text) {
  unsigned h = static_cast<unsigned>(i) * 2654435761u;
  for (unsigned k = 0; k < (h >> 20) % 2000; ++k) h = h * 1664525u + 1013904223u;
  text += std::to_string(i) + ":" + std::to_string(h % 97) + "\n";
}

std::string serial(size_t count) {
  std::string all, text;
  for (size_t i = 0; i < count; ++i) {
    text.clear();
    makeBlock(i, text);
    all += text;
  }
  return all;
}

TEST(OrderedBlocks, ConsumesEveryBlockOnceInOrderOnAnyNumberOfThreads) {
  for (int threads : {1, 2, 3, 8, 0})
    for (size_t count : {size_t(0), size_t(1), size_t(5), size_t(500)}) {
      std::string all;
      int calls = 0;
      orderedBlocks(count, threads, makeBlock, [&](const std::string& text) {
        all += text;
        ++calls;
      });
      EXPECT_EQ(all, serial(count)) << threads << " threads, " << count << " blocks";
      EXPECT_EQ(calls, static_cast<int>(count));
    }
}

TEST(OrderedBlocks, TheFirstErrorStopsTheWorkAndReachesTheCaller) {
  for (int threads : {1, 2, 4}) {
    std::vector<std::string> seen;
    auto produce = [](size_t i, std::string& text) {
      if (i == 37) throw std::runtime_error("block 37");
      makeBlock(i, text);
    };
    EXPECT_THROW(orderedBlocks(200, threads, produce, [&](const std::string& t) { seen.push_back(t); }),
                 std::runtime_error);
    ASSERT_LE(seen.size(), 37u);  // nothing after the failed block
    for (size_t i = 0; i < seen.size(); ++i) {
      std::string expected;
      makeBlock(i, expected);
      EXPECT_EQ(seen[i], expected);
    }
    int consumed = 0;
    EXPECT_THROW(orderedBlocks(200, threads, makeBlock,
                               [&](const std::string&) {
                                 if (++consumed == 3) throw std::runtime_error("disk full");
                               }),
                 std::runtime_error);
    EXPECT_EQ(consumed, 3);
  }
}

TEST(OrderedBlocks, AnyBlockTypeInOrderWithItsSlotReused) {
  for (int threads : {1, 2, 3}) {
    std::vector<size_t> all;
    size_t reused = 0;
    orderedBlocksOf<std::vector<size_t>>(
        300, threads,
        [&](size_t i, std::vector<size_t>& block) {
          if (block.capacity() > 0) ++reused;  // the slot's last block, left for its capacity
          block.clear();
          std::string text;
          makeBlock(i, text);  // uneven work
          EXPECT_FALSE(text.empty());
          for (size_t k = 0; k <= i % 4; ++k) block.push_back(10 * i + k);
        },
        [&](const std::vector<size_t>& block) { all.insert(all.end(), block.begin(), block.end()); });
    std::vector<size_t> expected;
    for (size_t i = 0; i < 300; ++i)
      for (size_t k = 0; k <= i % 4; ++k) expected.push_back(10 * i + k);
    EXPECT_EQ(all, expected) << threads << " threads";
    EXPECT_GT(reused, 0u) << threads << " threads";
  }
}

}  // namespace
}  // namespace vizir

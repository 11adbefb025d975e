// A long text file read and parsed on every core, its results joined in file order: the file
// from a line start on is cut into blocks of about `block_bytes` of whole lines (a line
// belongs to the block its first byte is in, so a block reads on to its last line's end), each
// block read and parsed on any thread (ordered_blocks.hpp), and its result consumed in file
// order with the number of its first line, which only the blocks before it can tell. What the
// telemetry CSV reader needs for days of 1 Hz rows.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/util/ordered_blocks.hpp"

namespace vizir {

/// Block `index`'s text: the lines that start in [offset + index * block_bytes, offset +
/// (index + 1) * block_bytes) of the file, each with its '\n' (but the file's last line,
/// when it has none). Throws InputError naming the file when it cannot be read.
std::string lineBlockText(const std::string& path, std::uint64_t file_bytes, std::uint64_t offset,
                          std::uint64_t block_bytes, std::uint64_t index);

/// The number of '\n' in text (memchr from line to line, not a test per character).
int countNewlines(std::string_view text);

/// The blocks of `path` (file_bytes long) from byte `offset`, a line start numbered
/// `first_line`: parse(text, block) on `threads` threads (<= 0: every core; the text is the
/// block's lines, see lineBlockText), then consume(block, first_line_of_block) in file order.
template <class Block, class Parse, class Consume>
void readLineBlocks(const std::string& path, std::uint64_t file_bytes, std::uint64_t offset, int first_line,
                    std::uint64_t block_bytes, int threads, Parse&& parse, Consume&& consume) {
  struct Parsed {
    Block block;
    int newlines = 0;  ///< lines ending in the block: where the next one's numbering starts
  };
  const std::uint64_t count = file_bytes > offset ? (file_bytes - offset + block_bytes - 1) / block_bytes : 0;
  int line = first_line;
  orderedBlocksOf<Parsed>(
      static_cast<size_t>(count), threads,
      [&](size_t i, Parsed& p) {
        const std::string text = lineBlockText(path, file_bytes, offset, block_bytes, i);
        p.newlines = countNewlines(text);
        parse(std::string_view(text), p.block);
      },
      [&](Parsed& p) {
        consume(p.block, line);
        line += p.newlines;
      });
}

}  // namespace vizir

#include "core/telemetry/line_blocks.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <string_view>

#include "core/util/errors.hpp"

namespace vizir {

int countNewlines(std::string_view text) {
  int n = 0;
  for (const char* p = text.data(); (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(text.data() + text.size() - p)))); ++p)
    ++n;
  return n;
}

std::string lineBlockText(const std::string& path, std::uint64_t file_bytes, std::uint64_t offset,
                          std::uint64_t block_bytes, std::uint64_t index) {
  const std::uint64_t from = offset + index * block_bytes;
  const std::uint64_t to = std::min(file_bytes, from + block_bytes);
  if (from >= to) return {};
  std::ifstream in(path, std::ios::binary);
  auto fail = [&] { return InputError(path + ": cannot read the file (did it change while being read?)"); };
  char chunk[4096];
  // The first line starting in the block: after the first '\n' from the byte before it on.
  std::uint64_t begin = from;
  if (index > 0) {
    in.seekg(static_cast<std::streamoff>(from - 1));
    for (std::uint64_t at = from - 1;;) {
      const std::streamsize got = in.read(chunk, sizeof chunk).gcount();
      if (got <= 0) return {};  // the file's last line started before the block
      const void* nl = std::memchr(chunk, '\n', static_cast<size_t>(got));
      if (nl) {
        begin = at + static_cast<std::uint64_t>(static_cast<const char*>(nl) - chunk) + 1;
        break;
      }
      at += static_cast<std::uint64_t>(got);
    }
    if (begin >= to) return {};  // no line starts in the block
    in.clear();
  }
  std::string text(static_cast<size_t>(to - begin), '\0');
  in.seekg(static_cast<std::streamoff>(begin));
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (!in || static_cast<std::uint64_t>(in.gcount()) != text.size()) throw fail();
  // On to the end of the block's last line.
  while (text.back() != '\n' && in.read(chunk, sizeof chunk).gcount() > 0) {
    const std::string_view more(chunk, static_cast<size_t>(in.gcount()));
    const size_t nl = more.find('\n');
    text.append(more.substr(0, nl == std::string_view::npos ? more.size() : nl + 1));
    if (nl != std::string_view::npos) break;
  }
  return text;
}

}  // namespace vizir

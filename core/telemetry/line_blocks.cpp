#include "core/telemetry/line_blocks.hpp"

#include <algorithm>
#include <fstream>
#include <string_view>

#include "core/util/errors.hpp"

namespace vizir {

std::string lineBlockText(const std::string& path, std::uint64_t file_bytes, std::uint64_t offset,
                          std::uint64_t block_bytes, std::uint64_t index) {
  const std::uint64_t from = offset + index * block_bytes;
  const std::uint64_t to = std::min(file_bytes, from + block_bytes);
  if (from >= to) return {};
  std::ifstream in(path, std::ios::binary);
  // From the byte before (is `from` a line start?) to the block's end.
  const std::uint64_t lead = index == 0 ? 0 : 1;
  std::string text(static_cast<size_t>(to - from + lead), '\0');
  in.seekg(static_cast<std::streamoff>(from - lead));
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (!in || static_cast<std::uint64_t>(in.gcount()) != text.size())
    throw InputError(path + ": cannot read the file (did it change while being read?)");
  size_t start = 0;
  if (lead) {
    start = text.find('\n');  // the end of the line that started before the block
    if (start == std::string::npos) return {};  // no line starts in the block
    ++start;
  }
  // On to the end of the block's last line.
  char chunk[4096];
  while (!text.empty() && text.back() != '\n' && in.read(chunk, sizeof chunk).gcount() > 0) {
    const std::string_view more(chunk, static_cast<size_t>(in.gcount()));
    const size_t nl = more.find('\n');
    text.append(more.substr(0, nl == std::string_view::npos ? more.size() : nl + 1));
    if (nl != std::string_view::npos) break;
  }
  return text.substr(start);
}

}  // namespace vizir

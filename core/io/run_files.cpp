#include "core/io/run_files.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "core/util/errors.hpp"

namespace vizir {
namespace fs = std::filesystem;

void checkInputFile(const std::string& path) {
  if (path.empty()) throw InputError("an input file name is empty");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path + ": cannot read the file: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the file: " + std::strerror(errno));
}

RunFiles::~RunFiles() = default;  // uncommitted temporaries are removed by AtomicOutputFile

RunFiles::Identity RunFiles::identify(const std::string& path) {
  Identity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.exists = true;
    id.regular = S_ISREG(st.st_mode);
    id.dev = st.st_dev;
    id.ino = st.st_ino;
  }
  std::error_code ec;
  const fs::path abs = fs::absolute(path, ec);
  const fs::path canonical = ec ? fs::path(path) : fs::weakly_canonical(abs, ec);
  id.normal = (ec ? abs : canonical).lexically_normal().string();
  return id;
}

bool RunFiles::same(const Identity& a, const Identity& b) {
  if (a.exists && b.exists) return a.dev == b.dev && a.ino == b.ino;
  return a.normal == b.normal;
}

void RunFiles::input(const std::string& path) {
  checkInputFile(path);
  inputs_.emplace_back(path, identify(path));
}

RunFiles::Identity RunFiles::checkOutput(const std::string& option, const std::string& path) const {
  const std::string opt = "option --" + option;
  if (path.empty()) throw InputError(opt + ": the file name is empty");
  const Identity id = identify(path);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw InputError(opt + " " + path + ": is a directory (give a file name)");
  const bool special = id.exists && !id.regular;
  if (!special) {
    const fs::path parent = fs::path(path).parent_path();
    const std::string folder = parent.empty() ? "." : parent.string();
    struct stat ps {};
    if (::stat(folder.c_str(), &ps) != 0)
      throw InputError(opt + " " + path + ": the folder " + folder + " does not exist");
    if (!S_ISDIR(ps.st_mode)) throw InputError(opt + " " + path + ": " + folder + " is not a folder");
    for (const auto& [in, in_id] : inputs_)
      if (same(id, in_id))
        throw InputError(opt + " " + path + ": is an input of this run (" + in +
                         "): it would be overwritten");
    for (const Output& o : outputs_)
      if (same(id, o.id))
        throw InputError(opt + " " + path + ": is also the output of --" + o.option +
                         " (" + o.path + "): give each output its own file");
  }
  return id;
}

void RunFiles::external(const std::string& option, const std::string& path) {
  outputs_.push_back(Output{option, path, checkOutput(option, path), nullptr});
}

void RunFiles::output(const std::string& option, const std::string& path) {
  const std::string opt = "option --" + option;
  Output o{option, path, checkOutput(option, path), nullptr};
  try {
    o.file = std::make_unique<AtomicOutputFile>(path);
  } catch (const std::runtime_error& e) {
    throw InputError(opt + ": " + e.what());
  }
  outputs_.push_back(std::move(o));
}

RunFiles::Output& RunFiles::find(const std::string& path) {
  for (Output& o : outputs_)
    if (o.path == path) return o;
  throw std::logic_error("RunFiles: " + path + " was not declared as an output");
}

std::ostream& RunFiles::stream(const std::string& path) {
  Output& o = find(path);
  if (!o.file) throw std::logic_error("RunFiles: " + path + " is written by another program");
  return o.file->stream();
}

void RunFiles::write(const std::string& path, const std::string& content) { stream(path) << content; }

void RunFiles::commit() {
  for (Output& o : outputs_)
    if (o.file) o.file->finish();
  for (Output& o : outputs_)
    if (o.file) o.file->publish();
}

}  // namespace vizir

#include "core/io/atomic_file.hpp"

#include <cstdio>
#include <fcntl.h>
#include <sys/stat.h>
#include <stdexcept>
#include <unistd.h>

namespace vizir {
namespace {

std::string tempNameFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

// An existing target that is not a regular file (/dev/null, /dev/stdout, a FIFO) is written in
// place: renaming a temporary file over it would replace the device with a plain file.
bool isSpecialFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

void syncAndRename(const std::string& tmp, const std::string& path) {
  int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename the temporary file into place");
  }
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::string& content) {
  AtomicOutputFile f(path);
  f.stream() << content;
  f.commit();
}

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)),
      direct_(isSpecialFile(path_)),
      tmp_path_(direct_ ? path_ : tempNameFor(path_)),
      out_(tmp_path_, std::ios::binary) {
  if (!out_) throw std::runtime_error(path_ + ": cannot open for writing");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) {
    out_.close();
    if (!direct_) std::remove(tmp_path_.c_str());
  }
}

void AtomicOutputFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": write failed");
  out_.close();
  if (!direct_) syncAndRename(tmp_path_, path_);
  committed_ = true;
}

}  // namespace vizir

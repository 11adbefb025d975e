#include "core/io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <stdexcept>
#include <unistd.h>

#include "core/io/temp_registry.hpp"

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

void sync(const std::string& tmp) {
  int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::string& content) {
  AtomicOutputFile f(path);
  f.stream() << content;
  f.commit();
}

AtomicOutputFile::AtomicOutputFile(std::string path)
    : path_(std::move(path)), direct_(isSpecialFile(path_)), tmp_path_(direct_ ? path_ : tempNameFor(path_)) {
  if (!direct_) registerTemporary(tmp_path_);  // before it exists: no window without cleanup
  errno = 0;
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const int err = errno;
    if (!direct_) unregisterTemporary(tmp_path_);
    throw std::runtime_error(path_ + ": cannot open for writing" + (err ? std::string(": ") + std::strerror(err) : ""));
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed_) return;
  out_.close();
  if (!direct_) {
    std::remove(tmp_path_.c_str());
    unregisterTemporary(tmp_path_);
  }
}

void AtomicOutputFile::finish() {
  if (finished_) return;
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": write failed (disk full?)");
  out_.close();
  if (!direct_) sync(tmp_path_);
  finished_ = true;
}

void AtomicOutputFile::publish() {
  finish();
  if (!direct_) {
    if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
      const int err = errno;
      std::remove(tmp_path_.c_str());
      unregisterTemporary(tmp_path_);
      committed_ = true;
      throw std::runtime_error(path_ + ": cannot rename the temporary file into place: " + std::strerror(err));
    }
    unregisterTemporary(tmp_path_);
  }
  committed_ = true;
}

void AtomicOutputFile::commit() { publish(); }

}  // namespace vizir

#include "core/io/atomic_file.hpp"

#include <cstdio>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

namespace vizir {
namespace {

std::string tempNameFor(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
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
    : path_(std::move(path)), tmp_path_(tempNameFor(path_)), out_(tmp_path_, std::ios::binary) {
  if (!out_) throw std::runtime_error(path_ + ": cannot open for writing");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
}

void AtomicOutputFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ": write failed");
  out_.close();
  syncAndRename(tmp_path_, path_);
  committed_ = true;
}

}  // namespace vizir

// Atomic output: everything is written to a temporary file beside the target and renamed over it
// only when complete, so a crash or an error never leaves a half-written file (doc/formats.md).
// The temporary (TARGET.tmp.PID) is registered for removal on SIGINT/SIGTERM/SIGHUP
// (core/io/temp_registry.hpp). Several outputs of one run: core/io/run_files.hpp.
#pragma once

#include <fstream>
#include <string>

namespace vizir {

/// Writes `content` to `path` atomically (temp file + fsync + rename). Throws std::runtime_error
/// naming the path on failure; the target is then untouched.
void writeFileAtomic(const std::string& path, const std::string& content);

/// A stream to `path` that appears under that name only on commit(); destroyed without commit()
/// (an exception, a cancel) it removes its temporary file and leaves any old target untouched.
/// An existing target that is not a regular file (/dev/null, /dev/stdout, a FIFO) is written
/// directly: renaming over it would replace the device by a plain file.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  /// finish() then publish().
  void commit();
  /// Flushes, closes and syncs the temporary; throws (naming the path) when a write failed.
  void finish();
  /// Renames the finished temporary into place.
  void publish();
  const std::string& path() const { return path_; }
  bool direct() const { return direct_; }  ///< written in place (a device or FIFO)

 private:
  std::string path_;
  bool direct_ = false;
  std::string tmp_path_;
  std::ofstream out_;
  bool finished_ = false;
  bool committed_ = false;
};

}  // namespace vizir

// The files one command run reads and writes (no data lost: doc/formats.md). Every input and output
// is declared before any computation; an output is refused (InputError naming the option) when
//  - its name is empty, it is a directory, or its folder is missing, not a folder or not writable
//    (the temporary is created at declaration: what cannot be created is said before computing);
//  - it resolves to an input of the run or to another output of the run: the same file by
//    identity (st_dev + st_ino) when it exists, else the same normalised absolute path (symlinked
//    folders resolved).
// Outputs are written to temporaries (TARGET.tmp.PID, removed on an error, a cancel, SIGINT or
// SIGTERM) and renamed into place together by commit(), once every one is complete. An existing
// output that is not a regular file (/dev/null, a FIFO) is written in place and exempt from the
// identity rule.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "core/io/atomic_file.hpp"

namespace vizir {

/// An input file the run will read: InputError "PATH: is a directory, not a file" or
/// "PATH: cannot read the file: REASON" when it cannot be.
void checkInputFile(const std::string& path);

class RunFiles {
 public:
  RunFiles() = default;
  RunFiles(const RunFiles&) = delete;
  RunFiles& operator=(const RunFiles&) = delete;
  ~RunFiles();

  /// Declares a file the run reads (checkInputFile). Declare inputs before outputs.
  void input(const std::string& path);
  /// Declares an output given by `--option PATH` and opens its temporary (see above).
  void output(const std::string& option, const std::string& path);
  /// Checks an output another program writes (the rules above) without opening it.
  void external(const std::string& option, const std::string& path);
  /// The temporary's stream of a declared output.
  std::ostream& stream(const std::string& path);
  /// Writes the whole content of a declared output.
  void write(const std::string& path, const std::string& content);
  /// Finishes every output (a failed write throws, nothing is renamed), then renames them all.
  void commit();

 private:
  struct Identity {
    bool exists = false, regular = false;
    unsigned long long dev = 0, ino = 0;
    std::string normal;  ///< absolute, symlinks of existing folders resolved
  };
  static Identity identify(const std::string& path);
  static bool same(const Identity& a, const Identity& b);

  struct Output {
    std::string option, path;
    Identity id;
    std::unique_ptr<AtomicOutputFile> file;
  };
  Output& find(const std::string& path);
  Identity checkOutput(const std::string& option, const std::string& path) const;

  std::vector<std::pair<std::string, Identity>> inputs_;
  std::vector<Output> outputs_;
};

}  // namespace vizir

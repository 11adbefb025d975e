// Errors as data: one problem found in an input file, with a stable code, the place (the file,
// and a JSON pointer or a line with its keyword) and the words printed for people. The CLI prints
// message(); programs and tests read the code and the place, never the words.
#pragma once

#include <optional>
#include <string>

#include "core/util/errors.hpp"

namespace vizir {

enum class DiagnosticCode {
  Rule,          ///< a rule of the format between values (overlap, triangle inequality, ...)
  File,          ///< the file cannot be read, is empty or a directory
  Syntax,        ///< not well-formed (JSON syntax, nesting too deep, a number out of range)
  WrongType,     ///< a value of the wrong JSON type or shape
  MissingKey,    ///< a required key is absent
  UnknownKey,    ///< a key the format does not have
  ForeignKey,    ///< a key of another kind ("not a key of a circular orbit")
  DuplicateKey,  ///< a key given twice in one object
  UnknownName,   ///< a name outside its list (orbit kind, law, ellipsoid, ...)
  NotFinite,     ///< NaN or infinite
  NotPositive,   ///< must be > 0
  OutOfRange,    ///< outside its interval
};

/// Stable identifier of a code ("out_of_range"), for programs and reports.
const char* diagnosticId(DiagnosticCode code);

struct Diagnostic {
  DiagnosticCode code = DiagnosticCode::Rule;
  std::string file;          ///< the file's label as the user named it
  std::string pointer;       ///< RFC 6901 JSON pointer ("" the document root)
  bool whole_file = false;   ///< about the whole file: no pointer
  std::optional<int> line;   ///< line in a line-oriented file (KVN, XML, CSV), when known
  std::string keyword;       ///< the key the problem is at (the pointer's last key)
  std::string text;          ///< what is wrong, in words

  /// "file:line: text" in a line-oriented file; "file: /pointer: text" in JSON; "file: text"
  /// for the whole file (text alone without a file).
  std::string message() const;
};

/// Bad input found in one file at one place: the diagnostic as data, what() its message().
class FileError : public InputError {
 public:
  explicit FileError(Diagnostic d) : InputError(d.message()), diagnostic_(std::move(d)) {}
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

/// Throws FileError "file:line: text" (the keyword: the one given, else the text's leading
/// KEYWORD of "KEYWORD = value: ...", "KEYWORD: ..." or "<ELEMENT>: ...").
[[noreturn]] void throwAtLine(const std::string& file, int line, const std::string& text,
                              DiagnosticCode code, const std::string& keyword = "");

/// The last object key of a JSON pointer, unescaped ("/routes/2/points_deg/0" -> "points_deg").
std::string lastKeyOf(const std::string& pointer);

}  // namespace vizir

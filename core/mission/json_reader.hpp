// Typed reading of a parsed JSON document with RFC 6901 paths in every message. Internal to
// core/mission (the scenario parser); not a general JSON library.
//
// Each value is read at an explicit path; a problem is recorded in `Diagnostics` and the target
// keeps its default, so one pass reports every structural error of a file.
#pragma once

#include <array>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/diagnostic.hpp"

namespace vizir::mission_detail {

using Json = nlohmann::ordered_json;

/// Problems found, each with its JSON pointer ("" is the whole document), its code and its text.
struct Diagnostics {
  struct Entry {
    std::string path;
    std::string message;
    bool whole_file = false;  ///< no JSON path (syntax error, empty file): "file: message"
    DiagnosticCode code = DiagnosticCode::Rule;
  };
  std::vector<Entry> entries;
  /// Paths whose values are not the user's (unreadable): no value rule is applied under them.
  std::vector<std::string> quiet_paths;
  void add(const std::string& path, const std::string& message,
           DiagnosticCode code = DiagnosticCode::Rule) {
    entries.push_back({path, message, false, code});
  }
  void quiet(const std::string& path) { quiet_paths.push_back(path); }
  void addFile(const std::string& message, DiagnosticCode code = DiagnosticCode::Syntax) {
    entries.push_back({"", message, true, code});
  }
};

/// The entry as data, in the file `file_label`.
Diagnostic toDiagnostic(const std::string& file_label, const Diagnostics::Entry& e);

/// "file: /path: message" (the root shows as "/"), or "file: message" for a whole-file entry.
std::string formatMessage(const std::string& file_label, const Diagnostics::Entry& e);

/// `parent` + "/" + escaped token (RFC 6901: '~' -> "~0", '/' -> "~1").
std::string childPath(const std::string& parent, const std::string& key);
std::string childPath(const std::string& parent, size_t index);

/// "a track", "an orthodromic": the indefinite article for a kind name.
std::string withArticle(const std::string& word);

/// "a string", "an object", ... for "expected a number, got a string".
std::string describeType(const Json& v);

/// Shortest-form number text for messages (91, 0.5, 1e-07).
std::string numberText(double x);

/// The closest of `candidates` to `key` when it is a plausible typo, else "".
std::string closestKey(const std::string& key, const std::vector<std::string>& candidates);

// Scalar readers: true and `out` set on success; false, a message and `out` untouched otherwise.
bool readNumber(const Json& v, const std::string& path, Diagnostics& d, double& out);
bool readInteger(const Json& v, const std::string& path, Diagnostics& d, int& out);
bool readBool(const Json& v, const std::string& path, Diagnostics& d, bool& out);
bool readString(const Json& v, const std::string& path, Diagnostics& d, std::string& out);
/// An array of exactly N numbers.
template <size_t N>
bool readNumbers(const Json& v, const std::string& path, Diagnostics& d,
                 std::array<double, N>& out);
/// A 3x3 matrix as an array of three rows of three numbers.
bool readMatrix3(const Json& v, const std::string& path, Diagnostics& d,
                 std::array<std::array<double, 3>, 3>& out);

/// One JSON object being read: its keys are looked up by name and every key the file has that
/// the reader was not told about is reported by `finish()` as unknown (with a suggestion).
class ObjectReader {
 public:
  /// `v` null means "section absent": every lookup then finds nothing and nothing is reported.
  ObjectReader(const Json* v, std::string path, Diagnostics& d);

  bool present() const { return obj_ != nullptr; }  ///< an object was given
  const std::string& path() const { return path_; }
  std::string pathOf(const std::string& key) const { return childPath(path_, key); }

  /// Declares keys as known without reading them (keys of another kind, read elsewhere).
  void allow(std::initializer_list<const char*> keys);
  /// The value under `key` (declares it known); nullptr when absent.
  const Json* get(const char* key);
  /// Like get(), and an error "required key is missing" when absent.
  const Json* require(const char* key);

  // Optional keys: absent leaves `out` as it is (the default).
  void number(const char* key, double& out);
  void number(const char* key, std::optional<double>& out);
  void integer(const char* key, int& out);
  void boolean(const char* key, bool& out);
  void string(const char* key, std::string& out);
  void vec3(const char* key, std::array<double, 3>& out);
  void matrix3(const char* key, std::array<std::array<double, 3>, 3>& out);

  /// Reports each key not declared. `foreign(key)` may return a specific message for a key that
  /// is known but does not belong here ("not a key of a circular orbit"); "" means unknown.
  template <class Foreign>
  void finish(Foreign foreign);
  void finish() {
    finish([](const std::string&) { return std::string(); });
  }

 private:
  const Json* obj_ = nullptr;
  std::string path_;
  Diagnostics& d_;
  std::set<std::string> known_;
};

// ---- templates --------------------------------------------------------------------------------

template <size_t N>
bool readNumbers(const Json& v, const std::string& path, Diagnostics& d,
                 std::array<double, N>& out) {
  if (!v.is_array() || v.size() != N) {
    d.add(path, "expected an array of " + std::to_string(N) + " numbers, got " +
                    (v.is_array() ? "an array of " + std::to_string(v.size()) + " elements"
                                  : describeType(v)),
          DiagnosticCode::WrongType);
    return false;
  }
  std::array<double, N> tmp{};
  bool ok = true;
  for (size_t i = 0; i < N; ++i) ok = readNumber(v[i], childPath(path, i), d, tmp[i]) && ok;
  if (ok) out = tmp;
  return ok;
}

template <class Foreign>
void ObjectReader::finish(Foreign foreign) {
  if (!obj_) return;
  std::vector<std::string> candidates(known_.begin(), known_.end());
  for (auto it = obj_->begin(); it != obj_->end(); ++it) {
    const std::string& key = it.key();
    if (known_.count(key)) continue;
    const std::string specific = foreign(key);
    if (!specific.empty()) {
      d_.add(childPath(path_, key), specific, DiagnosticCode::ForeignKey);
      continue;
    }
    const std::string guess = closestKey(key, candidates);
    d_.add(childPath(path_, key),
           guess.empty() ? "unknown key" : "unknown key (did you mean " + guess + "?)",
           DiagnosticCode::UnknownKey);
  }
}

}  // namespace vizir::mission_detail

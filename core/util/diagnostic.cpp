#include "core/util/diagnostic.hpp"

#include <cctype>

namespace vizir {

const char* diagnosticId(DiagnosticCode code) {
  switch (code) {
    case DiagnosticCode::Rule: return "rule";
    case DiagnosticCode::File: return "file";
    case DiagnosticCode::Syntax: return "syntax";
    case DiagnosticCode::WrongType: return "wrong_type";
    case DiagnosticCode::MissingKey: return "missing_key";
    case DiagnosticCode::UnknownKey: return "unknown_key";
    case DiagnosticCode::ForeignKey: return "foreign_key";
    case DiagnosticCode::DuplicateKey: return "duplicate_key";
    case DiagnosticCode::UnknownName: return "unknown_name";
    case DiagnosticCode::NotFinite: return "not_finite";
    case DiagnosticCode::NotPositive: return "not_positive";
    case DiagnosticCode::OutOfRange: return "out_of_range";
  }
  return "?";
}

std::string Diagnostic::message() const {
  if (line) return file + ":" + std::to_string(*line) + ": " + text;
  if (whole_file) return file.empty() ? text : file + ": " + text;
  return file + ": " + (pointer.empty() ? std::string("/") : pointer) + ": " + text;
}

void throwAtLine(const std::string& file, int line, const std::string& text, DiagnosticCode code,
                 const std::string& keyword) {
  Diagnostic d;
  d.code = code;
  d.file = file;
  d.line = line;
  d.text = text;
  d.keyword = keyword;
  if (d.keyword.empty() && text.size() > 2 && text[0] == '<') {  // "<ELEMENT>: ..." (XML)
    const size_t close = text.find('>');
    if (close != std::string::npos && text.compare(close, 2, ">:") == 0) d.keyword = text.substr(1, close - 1);
  }
  if (d.keyword.empty()) {
    size_t n = 0;
    while (n < text.size() && (std::isupper(static_cast<unsigned char>(text[n])) ||
                               std::isdigit(static_cast<unsigned char>(text[n])) || text[n] == '_'))
      ++n;
    if (n > 0 && (text.compare(n, 3, " = ") == 0 || text.compare(n, 1, ":") == 0))
      d.keyword = text.substr(0, n);
  }
  throw FileError(std::move(d));
}

std::string lastKeyOf(const std::string& pointer) {
  size_t end = pointer.size();
  while (end > 0) {
    const size_t slash = pointer.rfind('/', end - 1);
    if (slash == std::string::npos) return "";
    const std::string token = pointer.substr(slash + 1, end - slash - 1);
    bool index = !token.empty();
    for (char c : token) index = index && std::isdigit(static_cast<unsigned char>(c));
    if (!index) {
      std::string out;
      for (size_t i = 0; i < token.size(); ++i) {
        if (token[i] == '~' && i + 1 < token.size()) {
          out += token[i + 1] == '1' ? '/' : '~';
          ++i;
        } else {
          out += token[i];
        }
      }
      return out;
    }
    end = slash;
  }
  return "";
}

}  // namespace vizir

// CSV output as doc/formats.md fixes it: a header row, comma-separated, numbers printed so that
// they round-trip a double (the shortest such text; %.17g gives the same value back); a value
// that does not exist is an empty field.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace vizir {

class CsvRow {
 public:
  CsvRow& add(double x);  ///< NaN or infinity print as an empty field
  CsvRow& add(int x);
  CsvRow& add(const std::string& text);
  /// Free text (names, messages): quoted as RFC 4180 says when it holds a comma, a quote or a
  /// line break.
  CsvRow& addText(const std::string& text);
  CsvRow& empty();
  const std::string& text() const { return text_; }
  /// Empties the row, keeping its buffer (one row object for a whole file).
  void clear() {
    text_.clear();
    first_ = true;
  }

 private:
  void sep() {
    if (!first_) text_ += ',';
    first_ = false;
  }
  std::string text_;
  bool first_ = true;
};

void writeCsvHeader(std::ostream& out, const std::vector<std::string>& columns);
inline void writeCsvRow(std::ostream& out, const CsvRow& row) { out << row.text() << '\n'; }

/// Output times t0, t0 + step, ... up to t1, with t1 itself appended when the grid misses it.
std::vector<double> outputTimes(double t0_s, double t1_s, double step_s);

}  // namespace vizir

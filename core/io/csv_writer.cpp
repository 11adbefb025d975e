#include "core/io/csv_writer.hpp"

#include <cmath>

#include "core/io/shortest_double.hpp"

namespace vizir {

CsvRow& CsvRow::add(double x) {
  sep();
  if (std::isfinite(x)) {
    // Shortest text that reads back to the same double: exactly the value %.17g would give
    // back; std::to_chars's text (shortest_double.hpp), faster.
    char buf[kShortestDoubleRoom];
    text_.append(buf, static_cast<size_t>(writeShortest(buf, x) - buf));
  }
  return *this;
}

CsvRow& CsvRow::add(int x) {
  sep();
  text_ += std::to_string(x);
  return *this;
}

CsvRow& CsvRow::add(const std::string& s) {
  sep();
  text_ += s;
  return *this;
}

CsvRow& CsvRow::addText(const std::string& s) {
  sep();
  if (s.find_first_of(",\"\r\n") == std::string::npos) {
    text_ += s;
    return *this;
  }
  text_ += '"';
  for (char c : s) text_ += c == '"' ? std::string("\"\"") : std::string(1, c);
  text_ += '"';
  return *this;
}

CsvRow& CsvRow::empty() {
  sep();
  return *this;
}

void writeCsvHeader(std::ostream& out, const std::vector<std::string>& columns) {
  for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
}

std::vector<double> outputTimes(double t0_s, double t1_s, double step_s) {
  std::vector<double> t;
  const long n = static_cast<long>(std::floor((t1_s - t0_s) / step_s + 1e-9));
  for (long k = 0; k <= n; ++k) t.push_back(t0_s + k * step_s);
  if (t.back() < t1_s - 1e-9) t.push_back(t1_s);
  return t;
}

}  // namespace vizir

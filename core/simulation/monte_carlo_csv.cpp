#include "core/simulation/monte_carlo_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "core/io/csv_writer.hpp"
#include "core/util/errors.hpp"

namespace vizir {
namespace {

std::vector<std::string> columns() {
  std::vector<std::string> c{"study_runs", "base_seed", "run", "seed"};
  for (const char* a : {"xx", "yy", "zz"}) c.push_back(std::string("dJ_") + a + "_kg_m2");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("attitude_error_") + a + "_deg");
  for (const char* a : {"x", "y", "z"}) c.push_back(std::string("rate_error_") + a + "_deg_s");
  c.push_back("density_scale");
  c.push_back("ok");
  for (const std::string& n : monteCarloFigureNames()) c.push_back(n);
  c.push_back("error");
  return c;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

void writeMonteCarloCsv(std::ostream& out, const MonteCarloStudy& study) {
  writeCsvHeader(out, columns());
  for (const MonteCarloRun& r : study.runs) {
    CsvRow row;
    row.add(std::to_string(study.n_runs)).add(std::to_string(study.base_seed));
    row.add(std::to_string(r.index)).add(std::to_string(r.seed));
    for (const Eigen::Vector3d* v : {&r.inertia_error_diag_kg_m2, &r.attitude_error_deg, &r.rate_error_deg_s})
      row.add(v->x()).add(v->y()).add(v->z());
    row.add(r.density_scale).add(r.ok ? 1 : 0);
    for (double f : r.figures) row.add(f);
    std::string e = r.error;
    std::replace(e.begin(), e.end(), ',', ';');
    std::replace(e.begin(), e.end(), '\n', ' ');
    row.add(e);
    writeCsvRow(out, row);
  }
}

MonteCarloStudy readMonteCarloCsv(std::istream& in, const std::string& what) {
  const std::vector<std::string> cols = columns();
  std::string line;
  if (!std::getline(in, line) || split(line) != cols)
    throw InputError(what + ": line 1: not a Monte Carlo runs file (unexpected header)");
  MonteCarloStudy study;
  long line_no = 1;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    const std::string where = what + ": line " + std::to_string(line_no) + ": ";
    if (cells.size() != cols.size())
      throw InputError(where + "expected " + std::to_string(cols.size()) + " fields, got " +
                       std::to_string(cells.size()));
    auto integer = [&](size_t i) {
      char* end = nullptr;
      const unsigned long long v = std::strtoull(cells[i].c_str(), &end, 10);
      if (cells[i].empty() || *end) throw InputError(where + cols[i] + ": not a whole number");
      return v;
    };
    auto number = [&](size_t i) {
      if (cells[i].empty()) return std::nan("");
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (*end) throw InputError(where + cols[i] + ": not a number");
      return v;
    };
    const long n = static_cast<long>(integer(0));
    const std::uint64_t base = integer(1);
    if (first) {
      study.n_runs = n;
      study.base_seed = base;
      first = false;
    } else if (n != study.n_runs || base != study.base_seed) {
      throw InputError(where + "a different study (study_runs or base_seed differ)");
    }
    MonteCarloRun r;
    r.index = static_cast<long>(integer(2));
    r.seed = integer(3);
    for (int i = 0; i < 3; ++i) r.inertia_error_diag_kg_m2(i) = number(4 + i);
    for (int i = 0; i < 3; ++i) r.attitude_error_deg(i) = number(7 + i);
    for (int i = 0; i < 3; ++i) r.rate_error_deg_s(i) = number(10 + i);
    r.density_scale = number(13);
    r.ok = integer(14) != 0;
    for (size_t i = 0; i < monteCarloFigureNames().size(); ++i) r.figures.push_back(number(15 + i));
    r.error = cells.back();
    study.runs.push_back(r);
  }
  return study;
}

MonteCarloStudy mergeMonteCarloStudies(const std::vector<MonteCarloStudy>& shards) {
  MonteCarloStudy out;
  std::set<long> seen;
  bool first = true;
  for (const MonteCarloStudy& s : shards) {
    if (s.runs.empty()) continue;
    if (first) {
      out.n_runs = s.n_runs;
      out.base_seed = s.base_seed;
      first = false;
    } else if (s.n_runs != out.n_runs || s.base_seed != out.base_seed) {
      throw InputError("mc-merge: the shards belong to different studies (study_runs or base_seed differ)");
    }
    for (const MonteCarloRun& r : s.runs) {
      if (!seen.insert(r.index).second)
        throw InputError("mc-merge: run " + std::to_string(r.index) + " appears in more than one shard");
      out.runs.push_back(r);
    }
  }
  std::sort(out.runs.begin(), out.runs.end(),
            [](const MonteCarloRun& a, const MonteCarloRun& b) { return a.index < b.index; });
  return out;
}

}  // namespace vizir

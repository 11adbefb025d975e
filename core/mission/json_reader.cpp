#include "core/mission/json_reader.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>

namespace vizir::mission_detail {

Diagnostic toDiagnostic(const std::string& file_label, const Diagnostics::Entry& e) {
  Diagnostic d;
  d.code = e.code;
  d.file = file_label;
  d.pointer = e.path;
  d.whole_file = e.whole_file;
  d.keyword = lastKeyOf(e.path);
  d.text = e.message;
  return d;
}

std::string formatMessage(const std::string& file_label, const Diagnostics::Entry& e) {
  if (e.whole_file) return file_label + ": " + e.message;
  return file_label + ": " + (e.path.empty() ? std::string("/") : e.path) + ": " + e.message;
}

std::string childPath(const std::string& parent, const std::string& key) {
  std::string out = parent + "/";
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string childPath(const std::string& parent, size_t index) {
  return parent + "/" + std::to_string(index);
}

std::string withArticle(const std::string& word) {
  const bool vowel = !word.empty() && std::string("aeiou").find(word[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + word;
}

std::string describeType(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "an unsupported value";
  }
}

std::string numberText(double x) {
  // nlohmann prints the shortest text that reads back to the same double.
  if (std::isfinite(x) && x == std::floor(x) && std::fabs(x) < 1e15)
    return std::to_string(static_cast<long long>(x));
  return Json(x).dump();
}

namespace {
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string closestKey(const std::string& key, const std::vector<std::string>& candidates) {
  if (key.size() > 64) return "";  // no suggestion for garbage; keeps the cost bounded
  std::string best;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const auto& c : candidates) {
    const size_t dist = editDistance(key, c);
    if (dist < best_d) {
      best_d = dist;
      best = c;
    }
  }
  // A typo: at most 2 edits, and fewer than a third of the longer word.
  const size_t longest = std::max(key.size(), best.size());
  if (best.empty() || best_d > 2 || best_d * 3 > longest) return "";
  return best;
}

bool readNumber(const Json& v, const std::string& path, Diagnostics& d, double& out) {
  if (!v.is_number()) {
    d.add(path, "expected a number, got " + describeType(v), DiagnosticCode::WrongType);
    return false;
  }
  const double x = v.get<double>();
  if (!std::isfinite(x)) {  // the parser rejects overflow already; kept for safety
    d.add(path, "number is not finite", DiagnosticCode::NotFinite);
    return false;
  }
  out = x;
  return true;
}

bool readInteger(const Json& v, const std::string& path, Diagnostics& d, int& out) {
  if (v.is_number_integer()) {  // signed or unsigned
    if (v.is_number_unsigned() ? v.get<std::uint64_t>() > std::uint64_t(INT32_MAX)
                               : (v.get<std::int64_t>() > INT32_MAX ||
                                  v.get<std::int64_t>() < INT32_MIN)) {
      d.add(path, "integer " + v.dump() + " is out of range", DiagnosticCode::OutOfRange);
      return false;
    }
    out = v.get<int>();
    return true;
  }
  if (v.is_number_float()) {
    const double x = v.get<double>();
    if (x == std::floor(x) && std::fabs(x) <= INT32_MAX) {  // 128.0 is accepted as 128
      out = static_cast<int>(x);
      return true;
    }
    d.add(path, "expected an integer, got " + numberText(x), DiagnosticCode::WrongType);
    return false;
  }
  d.add(path, "expected an integer, got " + describeType(v), DiagnosticCode::WrongType);
  return false;
}

bool readBool(const Json& v, const std::string& path, Diagnostics& d, bool& out) {
  if (!v.is_boolean()) {
    d.add(path, "expected true or false, got " + describeType(v), DiagnosticCode::WrongType);
    return false;
  }
  out = v.get<bool>();
  return true;
}

bool readString(const Json& v, const std::string& path, Diagnostics& d, std::string& out) {
  if (!v.is_string()) {
    d.add(path, "expected a string, got " + describeType(v), DiagnosticCode::WrongType);
    return false;
  }
  out = v.get<std::string>();
  return true;
}

bool readMatrix3(const Json& v, const std::string& path, Diagnostics& d,
                 std::array<std::array<double, 3>, 3>& out) {
  if (!v.is_array() || v.size() != 3) {
    d.add(path, "expected a 3x3 matrix (three rows of three numbers), got " +
                    (v.is_array() ? "an array of " + std::to_string(v.size()) + " elements"
                                  : describeType(v)), DiagnosticCode::WrongType);
    return false;
  }
  std::array<std::array<double, 3>, 3> tmp{};
  bool ok = true;
  for (size_t i = 0; i < 3; ++i) ok = readNumbers<3>(v[i], childPath(path, i), d, tmp[i]) && ok;
  if (ok) out = tmp;
  return ok;
}

ObjectReader::ObjectReader(const Json* v, std::string path, Diagnostics& d)
    : path_(std::move(path)), d_(d) {
  if (v && !v->is_object()) {
    d_.add(path_, "expected an object, got " + describeType(*v), DiagnosticCode::WrongType);
    v = nullptr;
  }
  obj_ = v;
}

void ObjectReader::allow(std::initializer_list<const char*> keys) {
  for (const char* k : keys) known_.insert(k);
}

const Json* ObjectReader::get(const char* key) {
  known_.insert(key);
  if (!obj_) return nullptr;
  auto it = obj_->find(key);
  return it == obj_->end() ? nullptr : &*it;
}

const Json* ObjectReader::require(const char* key) {
  const Json* v = get(key);
  if (!v && obj_)
    d_.add(pathOf(key), std::string("required key \"") + key + "\" is missing", DiagnosticCode::MissingKey);
  return v;
}

void ObjectReader::number(const char* key, double& out) {
  if (const Json* v = get(key)) readNumber(*v, pathOf(key), d_, out);
}
void ObjectReader::number(const char* key, std::optional<double>& out) {
  double x = 0.0;
  if (const Json* v = get(key))
    if (readNumber(*v, pathOf(key), d_, x)) out = x;
}
void ObjectReader::integer(const char* key, int& out) {
  if (const Json* v = get(key)) readInteger(*v, pathOf(key), d_, out);
}
void ObjectReader::boolean(const char* key, bool& out) {
  if (const Json* v = get(key)) readBool(*v, pathOf(key), d_, out);
}
void ObjectReader::string(const char* key, std::string& out) {
  if (const Json* v = get(key)) readString(*v, pathOf(key), d_, out);
}
void ObjectReader::vec3(const char* key, std::array<double, 3>& out) {
  if (const Json* v = get(key)) readNumbers<3>(*v, pathOf(key), d_, out);
}
void ObjectReader::matrix3(const char* key, std::array<std::array<double, 3>, 3>& out) {
  if (const Json* v = get(key)) readMatrix3(*v, pathOf(key), d_, out);
}

}  // namespace vizir::mission_detail

#include "core/telemetry/ccsds_xml.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstring>
#include <pugixml.hpp>

#include "core/telemetry/ccsds_kvn.hpp"

namespace vizir {
namespace {

/// Byte offset -> line number.
class Lines {
 public:
  explicit Lines(const std::string& text) {
    starts_.push_back(0);
    for (size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  int of(ptrdiff_t offset) const {
    if (offset < 0) return 1;
    return static_cast<int>(std::upper_bound(starts_.begin(), starts_.end(), static_cast<size_t>(offset)) - starts_.begin());
  }
  int of(const pugi::xml_node& n) const { return of(n.offset_debug()); }

 private:
  std::vector<size_t> starts_;
};

bool isComment(const pugi::xml_node& n) { return upper(n.name()) == "COMMENT"; }

std::string textOf(const pugi::xml_node& n) { return trim(n.child_value()); }

bool hasElementChildren(const pugi::xml_node& n) {
  for (const pugi::xml_node& c : n.children())
    if (c.type() == pugi::node_element) return true;
  return false;
}

struct Reader {
  const std::string& path;
  const Lines& lines;
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& what, DiagnosticCode code) const {
    kvnError(path, lines.of(n), what, code);
  }

  /// Leaf children as fields (COMMENT skipped); an element with children is refused.
  std::vector<CcsdsField> fields(const pugi::xml_node& parent) const {
    std::vector<CcsdsField> out;
    for (const pugi::xml_node& c : parent.children()) {
      if (c.type() != pugi::node_element || isComment(c)) continue;
      if (hasElementChildren(c)) fail(c, std::string("<") + c.name() + ">: unexpected element in <" + parent.name() + ">", DiagnosticCode::UnknownKey);
      out.push_back({upper(c.name()), textOf(c), lines.of(c)});
    }
    return out;
  }

  /// The named leaf children of `n` in the order of `names` (all required).
  std::vector<std::string> named(const pugi::xml_node& n, const std::vector<std::string>& names) const {
    std::vector<std::string> out;
    for (const std::string& name : names) {
      const pugi::xml_node c = n.child(name.c_str());
      if (!c) fail(n, "<" + name + "> missing in <" + std::string(n.name()) + ">", DiagnosticCode::MissingKey);
      out.push_back(textOf(c));
    }
    return out;
  }

  void stateVector(const pugi::xml_node& n, CcsdsSegment& seg) const {
    std::vector<std::string> names = {"EPOCH", "X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"};
    if (n.child("X_DDOT") || n.child("Y_DDOT") || n.child("Z_DDOT"))
      names.insert(names.end(), {"X_DDOT", "Y_DDOT", "Z_DDOT"});
    for (const pugi::xml_node& c : n.children())
      if (c.type() == pugi::node_element && !isComment(c) && std::find(names.begin(), names.end(), c.name()) == names.end())
        fail(c, std::string("<") + c.name() + ">: unexpected element in <stateVector>", DiagnosticCode::UnknownKey);
    seg.data.push_back({lines.of(n), named(n, names)});
  }

  void covariance(const pugi::xml_node& n, CcsdsSegment& seg) const {
    static const std::array<const char*, 6> axis = {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"};
    CcsdsCovarianceBlock b;
    b.line = lines.of(n);
    std::array<std::array<std::string, 6>, 6> cell;
    std::array<std::array<int, 6>, 6> line{};
    for (const pugi::xml_node& c : n.children()) {
      if (c.type() != pugi::node_element || isComment(c)) continue;
      const std::string name = upper(c.name());
      if (name == "EPOCH" || name == "COV_REF_FRAME") {
        b.keys.push_back({name, textOf(c), lines.of(c)});
        if (name == "EPOCH") b.line = lines.of(c);
        continue;
      }
      bool known = false;
      for (size_t i = 0; i < 6 && !known; ++i)
        for (size_t j = 0; j <= i && !known; ++j)
          if (name == std::string("C") + axis[i] + "_" + axis[j]) {
            cell[i][j] = textOf(c);
            line[i][j] = lines.of(c);
            known = true;
          }
      if (!known) fail(c, "<" + std::string(c.name()) + ">: unexpected element in <covarianceMatrix>", DiagnosticCode::UnknownKey);
    }
    for (size_t i = 0; i < 6; ++i) {
      CcsdsRow r{0, {}};
      for (size_t j = 0; j <= i; ++j) {
        if (!line[i][j]) fail(n, "<C" + std::string(axis[i]) + "_" + axis[j] + "> missing in <covarianceMatrix>", DiagnosticCode::MissingKey);
        r.words.push_back(cell[i][j]);
        r.line = std::max(r.line, line[i][j]);
      }
      b.rows.push_back(r);
    }
    seg.covariance.push_back(b);
  }

  /// Depth-first leaves of an attitude state (COMMENT skipped).
  void leaves(const pugi::xml_node& n, std::vector<std::pair<std::string, std::string>>& out) const {
    for (const pugi::xml_node& c : n.children()) {
      if (c.type() != pugi::node_element || isComment(c)) continue;
      if (hasElementChildren(c)) leaves(c, out);
      else out.emplace_back(upper(c.name()), textOf(c));
    }
  }

  void attitudeState(const pugi::xml_node& n, CcsdsSegment& seg) const {
    std::vector<std::pair<std::string, std::string>> l;
    leaves(n, l);
    const auto epoch = std::find_if(l.begin(), l.end(), [](const auto& p) { return p.first == "EPOCH"; });
    if (epoch == l.end()) fail(n, "<EPOCH> missing in <attitudeState>", DiagnosticCode::MissingKey);
    CcsdsRow row{lines.of(n), {epoch->second}};
    l.erase(epoch);
    // QC Q1 Q2 Q3 and their _DOT, wherever written, scalar first.
    for (const char* suffix : {"", "_DOT"}) {
      const std::string s(suffix);
      const std::array<std::string, 4> q = {"QC" + s, "Q1" + s, "Q2" + s, "Q3" + s};
      auto first = std::find_if(l.begin(), l.end(), [&](const auto& p) { return std::find(q.begin(), q.end(), p.first) != q.end(); });
      if (first == l.end()) continue;
      std::vector<std::pair<std::string, std::string>> group;
      for (const std::string& name : q) {
        const auto it = std::find_if(l.begin(), l.end(), [&](const auto& p) { return p.first == name; });
        if (it == l.end()) fail(n, "<" + name + "> missing in <attitudeState>", DiagnosticCode::MissingKey);
        group.push_back(*it);
      }
      const size_t at = static_cast<size_t>(first - l.begin());
      l.erase(std::remove_if(l.begin(), l.end(), [&](const auto& p) { return std::find(q.begin(), q.end(), p.first) != q.end(); }), l.end());
      l.insert(l.begin() + static_cast<ptrdiff_t>(std::min(at, l.size())), group.begin(), group.end());
      seg.named_quaternion = true;
    }
    for (const auto& p : l) row.words.push_back(p.second);
    seg.data.push_back(row);
  }
};

}  // namespace

bool looksLikeXml(const std::string& text) {
  const auto b = text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
  return b != std::string::npos && text[b] == '<';
}

std::string xmlMessageKind(const std::string& text) {
  if (!looksLikeXml(text)) return {};
  pugi::xml_document doc;
  if (!doc.load_buffer(text.data(), text.size())) return {};
  const std::string root = upper(doc.document_element().name());
  return root == "OEM" || root == "AEM" ? root : std::string();
}

CcsdsMessage xmlMessage(const std::string& path, const std::string& text, const std::string& kind) {
  const Lines lines(text);
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_buffer(text.data(), text.size());
  if (!ok) kvnError(path, lines.of(ok.offset), std::string("not well-formed XML: ") + ok.description(), DiagnosticCode::Syntax);
  const Reader rd{path, lines};
  const pugi::xml_node root = doc.document_element();
  CcsdsMessage m;
  m.path = path;
  m.kind = kind;
  m.last_line = lines.of(static_cast<ptrdiff_t>(text.size()));
  const std::string version_key = "CCSDS_" + kind + "_VERS";
  if (upper(root.name()) != kind)
    rd.fail(root, "<" + std::string(root.name()) + ">: not an " + kind + " (root <" + upper(kind) + "> expected" +
                      (upper(root.name()) == "NDM" ? "; combined NDM instantiations are not read" : "") + ")", DiagnosticCode::Syntax);
  if (upper(root.attribute("id").value()) != version_key)
    rd.fail(root, "<" + std::string(root.name()) + ">: id=\"" + version_key + "\" expected", DiagnosticCode::Syntax);
  if (!root.attribute("version")) rd.fail(root, "<" + std::string(root.name()) + ">: version attribute missing", DiagnosticCode::MissingKey);
  m.version = {version_key, trim(root.attribute("version").value()), lines.of(root)};
  for (const pugi::xml_node& c : root.children()) {
    if (c.type() != pugi::node_element || isComment(c)) continue;
    const std::string name = c.name();
    if (name == "header") {
      m.header = rd.fields(c);
    } else if (name == "body") {
      for (const pugi::xml_node& s : c.children()) {
        if (s.type() != pugi::node_element || isComment(s)) continue;
        if (std::string(s.name()) != "segment") rd.fail(s, "<" + std::string(s.name()) + ">: unexpected in <body>", DiagnosticCode::UnknownKey);
        CcsdsSegment seg;
        seg.line = lines.of(s);
        const pugi::xml_node meta = s.child("metadata");
        if (!meta) rd.fail(s, "<metadata> missing in <segment>", DiagnosticCode::MissingKey);
        seg.meta = rd.fields(meta);
        const pugi::xml_node data = s.child("data");
        if (!data) rd.fail(s, "<data> missing in <segment>", DiagnosticCode::MissingKey);
        for (const pugi::xml_node& d : data.children()) {
          if (d.type() != pugi::node_element || isComment(d)) continue;
          const std::string dn = d.name();
          if (kind == "OEM" && dn == "stateVector") rd.stateVector(d, seg);
          else if (kind == "OEM" && dn == "covarianceMatrix") rd.covariance(d, seg);
          else if (kind == "AEM" && dn == "attitudeState") rd.attitudeState(d, seg);
          else rd.fail(d, "<" + dn + ">: unexpected element in <data>", DiagnosticCode::UnknownKey);
        }
        seg.end_line = lines.of(data);
        m.segments.push_back(std::move(seg));
      }
    } else {
      rd.fail(c, "<" + name + ">: unexpected element (header or body expected)", DiagnosticCode::UnknownKey);
    }
  }
  if (m.segments.empty()) kvnError(path, m.last_line, "no <segment> in the <body>", DiagnosticCode::Syntax);
  return m;
}

CcsdsMessage ccsdsMessage(const std::string& path, const std::string& text, const std::string& kind) {
  return looksLikeXml(text) ? xmlMessage(path, text, kind) : kvnMessage(path, text, kind);
}

}  // namespace vizir

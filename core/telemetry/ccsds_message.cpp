#include "core/telemetry/ccsds_message.hpp"

#include <fstream>
#include <sstream>

#include "core/telemetry/ccsds_kvn.hpp"
#include "core/util/errors.hpp"

namespace vizir {

const CcsdsField* findField(const std::vector<CcsdsField>& fields, const std::string& key) {
  for (const CcsdsField& f : fields)
    if (f.key == key) return &f;
  return nullptr;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the file");
  return ss.str();
}

CcsdsMessage kvnMessage(const std::string& path, const std::string& text, const std::string& kind) {
  const std::vector<KvnLine> lines = kvnLinesOf(text);
  CcsdsMessage m;
  m.path = path;
  m.kind = kind;
  const std::string version_key = "CCSDS_" + kind + "_VERS";
  if (lines.empty() || lines.front().key != version_key)
    kvnError(path, lines.empty() ? 1 : lines.front().number,
             "not an " + kind + ": " + version_key + " expected first", DiagnosticCode::Syntax);
  m.version = {lines.front().key, lines.front().value, lines.front().number};
  m.last_line = lines.back().number;
  // Header -> (Meta -> data block)+. The OEM's data follow META_STOP directly; the AEM's sit
  // between DATA_START and DATA_STOP.
  enum class State { Header, Meta, AfterMeta, Data, Covariance, BetweenSegments } st = State::Header;
  const bool aem = kind == "AEM";
  CcsdsSegment* seg = nullptr;
  for (size_t i = 1; i < lines.size(); ++i) {
    const KvnLine& l = lines[i];
    if (l.text.rfind("COMMENT", 0) == 0) continue;
    const auto beginMeta = [&] {
      if (seg && seg->data.empty() && seg->covariance.empty())
        kvnError(path, l.number, "META_START: the metadata block of line " + std::to_string(seg->line) +
                                     " has no data (a metadata block must be followed by its " +
                                     (aem ? "DATA_START ... DATA_STOP block)" : "state lines)"), DiagnosticCode::WrongType);
      m.segments.emplace_back();
      seg = &m.segments.back();
      seg->line = l.number;
      st = State::Meta;
    };
    switch (st) {
      case State::Header:
        if (l.text == "META_START") {
          beginMeta();
        } else if (l.keyValue()) {
          m.header.push_back({l.key, l.value, l.number});
        } else {
          kvnError(path, l.number, "'" + l.text + "': expected KEYWORD = value in the header or META_START", DiagnosticCode::Syntax);
        }
        break;
      case State::Meta:
        if (l.text == "META_STOP") {
          st = State::AfterMeta;
          seg->end_line = l.number;
        } else if (l.text == "META_START") {
          kvnError(path, l.number, "META_START inside the metadata block of line " + std::to_string(seg->line), DiagnosticCode::Syntax);
        } else if (!l.keyValue()) {
          kvnError(path, l.number, "'" + l.text + "': expected KEYWORD = value in the metadata", DiagnosticCode::Syntax);
        } else {
          seg->meta.push_back({l.key, l.value, l.number});
        }
        break;
      case State::AfterMeta:
      case State::Data:
      case State::BetweenSegments:
        if (l.text == "META_START") {
          if (aem && st == State::Data)
            kvnError(path, l.number, "META_START: the data block of line " + std::to_string(seg->line) +
                                         " is not closed (DATA_STOP expected)", DiagnosticCode::Syntax);
          if (st == State::AfterMeta && aem)
            kvnError(path, l.number, "META_START: DATA_START expected after the metadata block of line " +
                                         std::to_string(seg->line), DiagnosticCode::Syntax);
          beginMeta();
        } else if (aem && st != State::Data) {
          if (l.text != "DATA_START")
            kvnError(path, l.number, (l.keyValue() ? l.key : "'" + l.text + "'") +
                                         ": unexpected here (DATA_START or META_START expected)", DiagnosticCode::Syntax);
          if (st == State::BetweenSegments)
            kvnError(path, l.number, "DATA_START: a second data block for the metadata block of line " +
                                         std::to_string(seg->line), DiagnosticCode::Syntax);
          st = State::Data;
        } else if (aem && l.text == "DATA_STOP") {
          st = State::BetweenSegments;
          seg->end_line = l.number;
        } else if (!aem && l.text == "COVARIANCE_START") {
          st = State::Covariance;
        } else if (l.keyValue() || l.text == "DATA_START" || l.text == "DATA_STOP" || l.text == "META_STOP" ||
                   l.text == "COVARIANCE_STOP") {
          kvnError(path, l.number, (l.keyValue() ? l.key : l.text) + ": unexpected keyword among the data lines", DiagnosticCode::UnknownKey);
        } else {
          seg->data.push_back({l.number, splitWords(l.text)});
          seg->end_line = l.number;
          if (!aem) st = State::Data;
        }
        break;
      case State::Covariance:
        if (l.text == "COVARIANCE_STOP") {
          st = State::BetweenSegments;
          seg->end_line = l.number;
        } else if (l.key == "EPOCH") {
          seg->covariance.emplace_back();
          seg->covariance.back().line = l.number;
          seg->covariance.back().keys.push_back({l.key, l.value, l.number});
        } else if (l.key == "COV_REF_FRAME" && !seg->covariance.empty() && seg->covariance.back().rows.empty()) {
          seg->covariance.back().keys.push_back({l.key, l.value, l.number});
        } else if (l.keyValue() || l.text == "META_START" || l.text == "COVARIANCE_START") {
          kvnError(path, l.number, (l.keyValue() ? l.key : l.text) + ": unexpected in a covariance block "
                                                                        "(EPOCH, COV_REF_FRAME, matrix rows or COVARIANCE_STOP)", DiagnosticCode::UnknownKey);
        } else if (seg->covariance.empty()) {
          kvnError(path, l.number, "covariance row before the block's EPOCH", DiagnosticCode::Syntax);
        } else {
          seg->covariance.back().rows.push_back({l.number, splitWords(l.text)});
        }
        break;
    }
  }
  if (st == State::Meta) kvnError(path, m.last_line, "META_STOP missing: the metadata block of line " +
                                                         std::to_string(seg->line) + " is not closed", DiagnosticCode::MissingKey);
  if (st == State::Data && aem)
    kvnError(path, m.last_line, "DATA_STOP missing: the data block of line " + std::to_string(seg->line) + " is not closed", DiagnosticCode::MissingKey);
  if (st == State::Covariance) kvnError(path, m.last_line, "COVARIANCE_STOP missing", DiagnosticCode::MissingKey);
  if (m.segments.empty()) kvnError(path, m.last_line, "META_START missing: no metadata block", DiagnosticCode::MissingKey);
  if (seg->data.empty() && seg->covariance.empty())
    kvnError(path, seg->line, "META_START: the metadata block has no data", DiagnosticCode::Syntax);
  return m;
}

}  // namespace vizir

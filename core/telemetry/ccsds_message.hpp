// One CCSDS ephemeris message (OEM: ODM 502.0-B-2/-B-3; AEM: ADM 504.0-B-1/-B-2) as its two
// syntaxes share it: KVN (kvnMessage, here) and NDM/XML (ccsds_xml.hpp) both produce this
// structure, and one interpreter per message (oem.cpp, aem.cpp) checks keywords and values and
// turns it into telemetry. Every element keeps its source line for the messages
// "FILE:LINE: KEYWORD ...". Data rows are words in the order of the blue book's KVN data line
// (epoch first); XML's named elements are put into that order.
#pragma once

#include <string>
#include <vector>

namespace vizir {

struct CcsdsField {
  std::string key, value;
  int line = 0;
};

struct CcsdsRow {
  int line = 0;
  std::vector<std::string> words;
};

/// An OEM covariance matrix: EPOCH, optional COV_REF_FRAME, rows of the lower triangle.
struct CcsdsCovarianceBlock {
  int line = 0;                  ///< of its EPOCH
  std::vector<CcsdsField> keys;  ///< EPOCH, COV_REF_FRAME
  std::vector<CcsdsRow> rows;    ///< row i should hold i + 1 numbers
};

struct CcsdsSegment {
  int line = 0;  ///< META_START or <segment>
  std::vector<CcsdsField> meta;
  std::vector<CcsdsRow> data;
  std::vector<CcsdsCovarianceBlock> covariance;
  /// XML: quaternion components came named (QC, Q1, Q2, Q3) and were put scalar first, so
  /// QUATERNION_TYPE does not order them.
  bool named_quaternion = false;
  int end_line = 0;  ///< DATA_STOP, the last data line, or </segment>
};

struct CcsdsMessage {
  std::string path;
  std::string kind;    ///< "OEM" or "AEM"
  CcsdsField version;  ///< CCSDS_OEM_VERS / CCSDS_AEM_VERS
  std::vector<CcsdsField> header;
  std::vector<CcsdsSegment> segments;
  int last_line = 1;
};

/// The field of that key, or nullptr.
const CcsdsField* findField(const std::vector<CcsdsField>& fields, const std::string& key);

/// The KVN structure of `text` (read from `path`, for messages) for `kind` "OEM" or "AEM": the
/// version line first; header fields; META_START/META_STOP blocks each followed by its data (AEM
/// between DATA_START/DATA_STOP; OEM state lines and COVARIANCE_START/COVARIANCE_STOP blocks).
/// COMMENT lines are skipped. InputError "path:line: ..." for a structural error: a block not
/// closed, a metadata block without data, a keyword among data lines.
CcsdsMessage kvnMessage(const std::string& path, const std::string& text, const std::string& kind);

/// The whole file as text; InputError "path: cannot read the file".
std::string readTextFile(const std::string& path);

}  // namespace vizir

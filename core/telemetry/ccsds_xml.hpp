// CCSDS NDM/XML (CCSDS 505.0-B-1/-B-2 schemas: <oem> or <aem> with id="CCSDS_OEM_VERS" and
// version, <header>, <body>, <segment> of <metadata> and <data>) read with pugixml into the
// structure the KVN reader builds (ccsds_message.hpp), so one interpreter checks both syntaxes.
// Metadata and header elements become fields. OEM <stateVector> become rows EPOCH X Y Z X_DOT
// Y_DOT Z_DOT [X_DDOT Y_DDOT Z_DDOT] by element name; <covarianceMatrix> rows from CX_X ...
// CZ_DOT_Z_DOT. AEM <attitudeState>: its EPOCH, then its leaf elements in document order, the
// quaternion's QC Q1 Q2 Q3 (and QC_DOT ...) put scalar first by name. Every element keeps its line.
#pragma once

#include <string>

#include "core/telemetry/ccsds_message.hpp"

namespace vizir {

/// "OEM" or "AEM" when `text` is an XML document whose root is <oem> or <aem>; "" otherwise.
std::string xmlMessageKind(const std::string& text);

/// True when the first non-blank character of `text` is '<'.
bool looksLikeXml(const std::string& text);

/// NDM/XML text into the shared structure; InputError "path:line: ..." when it is not
/// well-formed, is not a `kind` message, or an element is missing or unexpected.
CcsdsMessage xmlMessage(const std::string& path, const std::string& text, const std::string& kind);

/// XML or KVN by looksLikeXml().
CcsdsMessage ccsdsMessage(const std::string& path, const std::string& text, const std::string& kind);

}  // namespace vizir

#pragma once
// Text for markup formats: base64 for images inlined in HTML, and escaping for HTML and SVG
// text (the SVG plots here and the study's HTML pages). Numbers: core/format.h.
#include <string>
#include <vector>

#include "imphoton/core/format.h"

namespace imphoton::io {

/// Base64 of bytes (for images inlined in HTML reports).
std::string base64(const std::vector<unsigned char>& in);

/// Escapes &, <, > and " for HTML and SVG text.
std::string escapeMarkup(const std::string& s);

}  // namespace imphoton::io

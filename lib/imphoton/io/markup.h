#pragma once
// Text for markup formats: numbers for a report's text, base64 for images inlined in HTML,
// and escaping for HTML and SVG text (the SVG plots here and the study's HTML pages).
#include <string>
#include <vector>

namespace imphoton::io {

/// A number for a report's text with `digits` significant digits; "–" when not finite.
std::string formatNumber(double v, int digits);

/// Base64 of bytes (for images inlined in HTML reports).
std::string base64(const std::vector<unsigned char>& in);

/// Escapes &, <, > and " for HTML and SVG text.
std::string escapeMarkup(const std::string& s);

}  // namespace imphoton::io

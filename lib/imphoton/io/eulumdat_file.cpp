// EULUMDAT photometric files (.ldt; A. W. Stockmar, "EULUMDAT - ein Leuchtendatenformat für
// den europäischen Beleuchtungsplaner", Licht '90, and "EULUMDAT/2", CIBSE 1998): one field
// per line up to the lamp sets, then the direct ratios, the C and gamma angles and the
// intensities in cd per 1000 lm of lamp flux, of the planes the symmetry indicator keeps.
#include <algorithm>
#include <cmath>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/io/photometric_file.h"
#include "imphoton/io/photometric_tokens.h"

namespace imphoton::io {
namespace {

using detail::CSymmetry;
using detail::NumberStream;
using detail::trim;

/// Field n (1-based line) of the fixed header as a number.
class Header {
  public:
    Header(const std::vector<std::string>& lines, const std::string& label)
        : m_lines(lines), m_label(label) {}
    const std::string& text(size_t line, const char* what) const {
        if (line > m_lines.size())
            throw InputError(m_label + ": the file ends before line " + std::to_string(line) +
                             " (" + what + ")");
        return m_lines[line - 1];
    }
    double number(size_t line, const char* what) const {
        std::vector<std::string> one{text(line, what)};
        NumberStream s(one, 0, m_label, true);
        if (s.atEnd())
            throw InputError(m_label + ":" + std::to_string(line) + ": expected " + what +
                             ", found an empty line");
        try {
            return s.number(what);
        } catch (const InputError&) {
            throw InputError(m_label + ":" + std::to_string(line) + ": expected " + what +
                             ", found '" + one[0] + "'");
        }
    }
    int integer(size_t line, const char* what) const {
        const double v = number(line, what);
        if (v != std::floor(v))
            throw InputError(m_label + ":" + std::to_string(line) + ": expected " + what +
                             " (a whole number), found '" + m_lines[line - 1] + "'");
        return static_cast<int>(v);
    }

  private:
    const std::vector<std::string>& m_lines;
    const std::string& m_label;
};

// The counts of C planes and intensities, and what the symmetry asks of them.
void checkCounts(const std::string& label, int isym, int mc, int ng) {
    if (mc < 1 || mc > 100000)
        throw InputError(label + ":4: the number of C planes (" + std::to_string(mc) +
                         ") must be at least 1");
    if (ng < 2 || ng > 100000)
        throw InputError(label + ":6: the number of intensities per plane (" + std::to_string(ng) +
                         ") must be at least 2");
    if ((isym == 2 || isym == 3) && mc % 2 != 0)
        throw InputError(label + ":4: symmetry " + std::to_string(isym) +
                         " needs an even number of C planes, the file has " + std::to_string(mc));
    if (isym == 4 && mc % 4 != 0)
        throw InputError(label +
                         ":4: symmetry 4 needs a number of C planes divisible by 4, the "
                         "file has " +
                         std::to_string(mc));
}

// The luminous area (mm in the file): length or diameter, width (0: circular), side heights.
void readLuminousArea(const Header& f, const std::string& label, PhotometricData* out) {
    PhotometricData& d = *out;
    const double la = f.number(16, "the length or diameter of the luminous area (mm)") * 1e-3;
    const double wa = f.number(17, "the width of the luminous area (mm)") * 1e-3;
    double ha = 0;
    for (size_t l = 18; l <= 21; ++l)
        ha = std::max(ha, f.number(l, "a height of the luminous area (mm)") * 1e-3);
    if (la < 0 || wa < 0 || ha < 0)
        throw InputError(label + ":16: the luminous area's dimensions must not be negative");
    if (la > 0) {
        d.length = la, d.width = wa > 0 ? wa : la, d.height = ha;
        d.opening = wa > 0 ? (ha > 0 ? OpeningShape::Box : OpeningShape::Rectangle)
                           : (ha > 0 ? OpeningShape::Cylinder : OpeningShape::Ellipse);
    }
}

}  // namespace

PhotometricData parseEulumdat(const std::string& text, const std::string& label) {
    const std::vector<std::string> lines = detail::splitLines(text);
    const Header f(lines, label);
    PhotometricData d;
    d.source = label;
    d.format = "EULUMDAT";
    d.type = PhotometryType::C;
    const int isym = f.integer(3, "the symmetry indicator Isym (0 to 4)");
    if (isym < 0 || isym > 4)
        throw InputError(label + ":3: unknown symmetry indicator " + std::to_string(isym) +
                         " (expected 0 to 4)");
    const int mc = f.integer(4, "the number of C planes Mc");
    const int ng = f.integer(6, "the number of intensities per C plane Ng");
    checkCounts(label, isym, mc, ng);
    d.keywords = {{"company", trim(f.text(1, "the company identification"))},
                  {"report", trim(f.text(8, "the measurement report number"))},
                  {"luminaire", trim(f.text(9, "the luminaire name"))},
                  {"number", trim(f.text(10, "the luminaire number"))},
                  {"date", trim(f.text(12, "the date and user"))}};
    readLuminousArea(f, label, &d);
    const double dff = f.number(22, "the downward flux fraction DFF (%)");
    const double lorl = f.number(23, "the light output ratio LORL (%)");
    const double conversion = f.number(24, "the conversion factor for luminous intensities");
    const int sets = f.integer(26, "the number of standard sets of lamps");
    if (sets < 1 || sets > 1000)
        throw InputError(label + ":26: the number of lamp sets must be at least 1");
    // Set 1 is the lamps the data are for: its total flux scales the cd/klm values.
    const double lampFlux = f.number(29, "the total luminous flux of the lamps (lm)");
    d.keywords.push_back({"lamps", trim(f.text(28, "the type of lamps"))});
    if (!(lampFlux > 0)) throw InputError(label + ":29: the lamps' total flux must be above 0 lm");
    const size_t anglesFrom = 26 + 6 * static_cast<size_t>(sets) + 10;  // after the direct ratios
    NumberStream in(lines, anglesFrom, label, true);
    const std::vector<double> c = in.numbers(static_cast<size_t>(mc), "C angle");
    const std::vector<double> g = in.numbers(static_cast<size_t>(ng), "gamma angle");
    size_t first = 0, stored = static_cast<size_t>(mc);
    CSymmetry sym = CSymmetry::None;
    switch (isym) {
        case 1:
            stored = 1, sym = CSymmetry::Rotational;
            break;
        case 2:
            stored = mc / 2 + 1, sym = CSymmetry::Plane0_180;
            break;
        case 3:
            first = mc / 4, stored = mc / 2 + 1, sym = CSymmetry::Plane90_270;
            break;
        case 4:
            stored = mc / 4 + 1, sym = CSymmetry::Quadrants;
            break;
        default:
            break;
    }
    if (first + stored > c.size() && isym != 1)
        throw InputError(label + ": symmetry " + std::to_string(isym) +
                         " needs C planes the "
                         "file does not list");
    std::vector<double> storedC(c.begin() + first, c.begin() + first + stored);
    if (isym == 1) storedC = {0.0};
    const double scale = lampFlux / 1000.0 * (conversion > 0 ? conversion : 1.0);
    std::vector<double> cd(stored * static_cast<size_t>(ng));
    for (size_t k = 0; k < cd.size(); ++k) {
        const int at = in.line();
        if (in.atEnd())
            throw InputError(label + ": the file ends after " + std::to_string(k) + " of " +
                             std::to_string(cd.size()) + " intensities (" + std::to_string(stored) +
                             " C planes x " + std::to_string(ng) + " gamma angles for symmetry " +
                             std::to_string(isym) + ")");
        const double v = in.number("an intensity (cd/klm)");
        if (v < 0)
            throw InputError(label + ":" + std::to_string(at) + ": intensity " + std::to_string(v) +
                             " is negative");
        cd[k] = v * scale;
    }
    if (!in.atEnd())
        in.fail(std::to_string(in.remaining()) +
                " values after the intensities (do Mc, Ng and the symmetry match the file?)");
    for (size_t i = 1; i < g.size(); ++i)
        if (!(g[i] > g[i - 1])) throw InputError(label + ": the gamma angles must increase");
    for (size_t i = 1; i < storedC.size(); ++i)
        if (!(storedC[i] > storedC[i - 1]))
            throw InputError(label + ": the C angles must increase");
    d.vertical = g;
    detail::unfoldTypeC(storedC, cd, static_cast<size_t>(ng), sym, label, &d);
    d.lampFlux = lampFlux;
    if (lorl > 0) d.declaredFlux = lorl / 100.0 * lampFlux;
    if (dff >= 0 && dff <= 100) d.declaredDownwardFraction = dff / 100.0;
    return d;
}

}  // namespace imphoton::io

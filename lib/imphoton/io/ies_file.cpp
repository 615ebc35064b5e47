// IES LM-63 photometric files (ANSI/IES LM-63-2019, "Standard File Format for the Electronic
// Transfer of Photometric Data and Related Information", and its 1986-2002 editions): the
// header line, keyword lines up to TILT=, the tilt data, then free-format numbers.
#include <cmath>
#include <filesystem>
#include <string>

#include "imphoton/core/error.h"
#include "imphoton/io/photometric_file.h"
#include "imphoton/io/photometric_tokens.h"
#include "imphoton/io/text_file.h"

namespace imphoton::io {
namespace {

using detail::CSymmetry;
using detail::NumberStream;
using detail::trim;

/// The lamp-to-luminaire geometry, the angles and the multipliers of TILT data.
void readTilt(NumberStream& in, PhotometricData* d) {
    const int geometry = in.integer("the lamp-to-luminaire geometry (1, 2 or 3)");
    if (geometry < 1 || geometry > 3)
        in.fail("lamp-to-luminaire geometry " + std::to_string(geometry) + " is not 1, 2 or 3");
    const int n = in.integer("the number of tilt angles");
    if (n < 1 || n > 10000) in.fail("the number of tilt angles must be in [1, 10000]");
    d->tiltAngles = in.numbers(static_cast<size_t>(n), "tilt angle");
    d->tiltFactors = in.numbers(static_cast<size_t>(n), "tilt multiplier");
    for (int i = 0; i < n; ++i) {
        if (i > 0 && !(d->tiltAngles[i] > d->tiltAngles[i - 1]))
            in.fail("the tilt angles must increase");
        if (d->tiltFactors[i] < 0) in.fail("a tilt multiplier is negative");
    }
}

/// LM-63-2019 table 1: the signs of width, length and height give the opening's shape.
void setOpening(double w, double l, double h, const std::string& where, PhotometricData* d) {
    constexpr double kTiny = 1e-9;
    const auto zero = [](double v) { return std::fabs(v) < kTiny; };
    d->width = std::fabs(w), d->length = std::fabs(l), d->height = std::fabs(h);
    if (zero(w) && zero(l) && zero(h)) {
        d->opening = OpeningShape::Point;
    } else if (w > 0 && l > 0) {
        if (h < -kTiny)
            throw InputError(where + "a rectangular opening cannot have a negative height");
        d->opening = zero(h) ? OpeningShape::Rectangle : OpeningShape::Box;
    } else if (w < 0 && l <= kTiny) {
        if (zero(l)) d->length = d->width;  // a circle: the width is its diameter
        d->opening = zero(h) ? OpeningShape::Ellipse
                             : (h > 0 ? OpeningShape::Cylinder : OpeningShape::Ellipsoid);
    } else if (w < 0 && l > 0 && h < 0) {
        d->opening = OpeningShape::CylinderX;
    } else if (w > 0 && l < 0 && h < 0) {
        d->opening = OpeningShape::CylinderY;
    } else {
        throw InputError(where + "the luminous opening (width " + std::to_string(w) + ", length " +
                         std::to_string(l) + ", height " + std::to_string(h) +
                         ") is none of the shapes of LM-63-2019 table 1");
    }
}

}  // namespace

namespace {

// The first line (the standard's version) and the keywords up to the TILT line ([MORE]
// continues the keyword before it); the index of the TILT line, or lines.size().
size_t readIesHeader(const std::vector<std::string>& lines, PhotometricData* out, bool* lm1995) {
    size_t li = 0;
    const std::string head = trim(lines[0]);
    if (head.rfind("IESNA:LM-63-", 0) == 0 || head.rfind("IES:LM-63-", 0) == 0) {
        out->format = "IES " + head.substr(head.find(':') + 1);
        *lm1995 = head.find("1995") != std::string::npos;
        li = 1;
    } else if (head.rfind("IESNA91", 0) == 0) {
        out->format = "IES LM-63-1991";
        li = 1;
    } else {
        out->format = "IES LM-63-1986";
    }
    for (; li < lines.size(); ++li) {
        const std::string s = trim(lines[li]);
        if (s.rfind("TILT=", 0) == 0 || s.rfind("TILT =", 0) == 0) break;
        if (s.empty()) continue;
        if (s[0] == '[' && s.find(']') != std::string::npos) {
            const std::string key = s.substr(0, s.find(']') + 1);
            const std::string value = trim(s.substr(s.find(']') + 1));
            if (key == "[MORE]" && !out->keywords.empty())
                out->keywords.back().second += " " + value;
            else
                out->keywords.push_back({key, value});
        } else {
            out->keywords.push_back({"", s});  // LM-63-1986: free text
        }
    }
    return li;
}

// Type C: vertical angles in [0, 180], the horizontal range naming the symmetry.
void setTypeC(const std::vector<double>& v, const std::vector<double>& hz,
              const std::vector<double>& cd, const std::string& label, PhotometricData* out) {
    PhotometricData& d = *out;
    const size_t nh = hz.size(), nv = v.size();
    if (v.front() < 0 || v.back() > 180)
        throw InputError(label + ": type C vertical angles must lie in [0, 180]");
    CSymmetry sym;
    const double f = hz.front(), b = hz.back();
    if (nh == 1 && f == 0)
        sym = CSymmetry::Rotational;
    else if (f == 0 && b == 90)
        sym = CSymmetry::Quadrants;
    else if (f == 0 && b == 180)
        sym = CSymmetry::Plane0_180;
    else if (f == 90 && b == 270)
        sym = CSymmetry::Plane90_270;
    else if (f == 0 && b > 180 && b <= 360)
        sym = CSymmetry::None;
    else
        throw InputError(label + ": horizontal angles from " + std::to_string(f) + " to " +
                         std::to_string(b) +
                         " are no symmetry of type C (expected 0, 0-90, 0-180, 90-270 or "
                         "0-360)");
    d.vertical = v;
    detail::unfoldTypeC(hz, cd, nv, sym, label, &d);
}

// Types A and B: angles in [-90, 90] (A: horizontal to [-180, 180]); a table starting at
// 0 is symmetric about 0 and is mirrored.
void setTypesAB(const std::vector<double>& v, const std::vector<double>& hz,
                const std::vector<double>& cd, const std::string& label, PhotometricData* out) {
    PhotometricData& d = *out;
    const size_t nh = hz.size(), nv = v.size();
    const double hLimit = d.type == PhotometryType::A ? 180 : 90;
    if (v.front() < -90 || v.back() > 90)
        throw InputError(label + ": type A and B vertical angles must lie in [-90, 90]");
    if (hz.front() < -hLimit || hz.back() > hLimit)
        throw InputError(label + ": horizontal angles must lie in [" +
                         std::to_string(int(-hLimit)) + ", " + std::to_string(int(hLimit)) + "]");
    if (nh < 2) throw InputError(label + ": types A and B need at least two horizontal angles");
    const auto mirror = [](const std::vector<double>& a) {
        std::vector<double> m;
        for (size_t i = a.size(); i-- > 1;) m.push_back(-a[i]);
        m.insert(m.end(), a.begin(), a.end());
        return m;
    };
    const bool mirrorH = hz.front() == 0, mirrorV = v.front() == 0;
    const std::vector<double> H = mirrorH ? mirror(hz) : hz, V = mirrorV ? mirror(v) : v;
    const auto src = [&](size_t i, size_t n, bool m) {
        return m ? (i < n - 1 ? n - 1 - i : i - (n - 1)) : i;
    };
    d.candela.assign(H.size() * V.size(), 0.0);
    for (size_t i = 0; i < H.size(); ++i)
        for (size_t j = 0; j < V.size(); ++j)
            d.candela[i * V.size() + j] =
                cd[src(i, hz.size(), mirrorH) * nv + src(j, v.size(), mirrorV)];
    d.horizontal = H;
    d.vertical = V;
}

}  // namespace

PhotometricData parseIes(const std::string& text, const std::string& label,
                         const std::string& baseDir) {
    const std::vector<std::string> lines = detail::splitLines(text);
    PhotometricData d;
    d.source = label;
    if (lines.empty()) throw InputError(label + ": empty file");
    bool lm1995 = false;
    size_t li = readIesHeader(lines, &d, &lm1995);
    if (li >= lines.size())
        throw InputError(label + ": no TILT= line (is this an IES LM-63 file?)");
    const std::string tilt = trim(trim(lines[li]).substr(trim(lines[li]).find('=') + 1));
    NumberStream in(lines, li + 1, label);
    if (tilt == "INCLUDE") {
        readTilt(in, &d);
    } else if (tilt != "NONE") {
        std::filesystem::path p(tilt);
        if (!p.is_absolute()) p = std::filesystem::path(baseDir) / p;
        const std::string tiltText = readTextFile(p.string(), "tilt file named on its TILT= line");
        NumberStream t(detail::splitLines(tiltText), 0, p.string());
        readTilt(t, &d);
    }

    const int lamps = in.integer("the number of lamps");
    const double lumens = in.number("the lumens per lamp");
    const double multiplier = in.number("the candela multiplier");
    const int nv = in.integer("the number of vertical angles");
    const int nh = in.integer("the number of horizontal angles");
    const int type = in.integer("the photometric type (1 = C, 2 = B, 3 = A)");
    const int units = in.integer("the units type (1 = feet, 2 = metres)");
    const std::string dimsAt = label + ":" + std::to_string(in.line()) + ": ";
    const double w = in.number("the luminous opening's width");
    const double l = in.number("the luminous opening's length");
    const double h = in.number("the luminous opening's height");
    const double ballast = in.number("the ballast factor");
    const double blpf = in.number(lm1995 ? "the ballast-lamp photometric factor"
                                         : "the file generation type (future use)");
    in.number("the input watts");
    if (multiplier < 0) throw InputError(label + ": the candela multiplier is negative");
    if (ballast < 0) throw InputError(label + ": the ballast factor is negative");
    if (nv < 2 || nv > 100000)
        throw InputError(label + ": the number of vertical angles (" + std::to_string(nv) +
                         ") must be at least 2");
    if (nh < 1 || nh > 100000)
        throw InputError(label + ": the number of horizontal angles (" + std::to_string(nh) +
                         ") must be at least 1");
    if (type < 1 || type > 3)
        throw InputError(label + ": unknown photometric type " + std::to_string(type) +
                         " (expected 1 = C, 2 = B or 3 = A)");
    if (units != 1 && units != 2)
        throw InputError(label + ": unknown units type " + std::to_string(units) +
                         " (expected 1 = feet or 2 = metres)");
    d.type = type == 1 ? PhotometryType::C : (type == 2 ? PhotometryType::B : PhotometryType::A);
    const double toMetres = units == 1 ? 0.3048 : 1.0;
    setOpening(w * toMetres, l * toMetres, h * toMetres, dimsAt, &d);

    const int anglesLine = in.line();
    std::vector<double> v = in.numbers(static_cast<size_t>(nv), "vertical angle");
    std::vector<double> hz = in.numbers(static_cast<size_t>(nh), "horizontal angle");
    const auto increasing = [&](const std::vector<double>& a, const char* what) {
        for (size_t i = 1; i < a.size(); ++i)
            if (!(a[i] > a[i - 1]))
                throw InputError(label + ":" + std::to_string(anglesLine) + ": the " + what +
                                 " angles must increase (" + std::to_string(a[i - 1]) + " then " +
                                 std::to_string(a[i]) + "; do the angle counts match the file?)");
    };
    increasing(v, "vertical");
    increasing(hz, "horizontal");
    const double scale = multiplier * ballast * (lm1995 ? blpf : 1.0);
    std::vector<double> cd(static_cast<size_t>(nv) * nh);
    for (size_t k = 0; k < cd.size(); ++k) {
        const int at = in.line();
        if (in.atEnd())
            throw InputError(label + ": the file ends after " + std::to_string(k) + " of " +
                             std::to_string(cd.size()) + " candela values (" + std::to_string(nh) +
                             " horizontal x " + std::to_string(nv) + " vertical angles)");
        const double c = in.number("a candela value");
        if (c < 0)
            throw InputError(label + ":" + std::to_string(at) + ": candela value " +
                             std::to_string(c) + " is negative");
        cd[k] = c * scale;
    }
    if (!in.atEnd())
        in.fail(std::to_string(in.remaining()) +
                " values after the candela table (do the angle counts match the file?)");
    if (lumens > 0) d.lampFlux = lamps * lumens * multiplier * ballast;

    if (d.type == PhotometryType::C)
        setTypeC(v, hz, cd, label, &d);
    else
        setTypesAB(v, hz, cd, label, &d);
    return d;
}

}  // namespace imphoton::io

#include "imphoton/io/radiance_hdr.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "imphoton/core/error.h"
#include "imphoton/core/math.h"
#include "imphoton/io/text_file.h"

namespace imphoton::io {
namespace {

constexpr int kMinRle = 8, kMaxRle = 0x7fff;  // new-style run-length scanline widths

/// Ward's shared-exponent encoding: the largest component's exponent for all three.
void toRgbe(double r, double g, double b, unsigned char* out) {
    const double v = std::max({r, g, b});
    if (!(v > 1e-32)) {
        out[0] = out[1] = out[2] = out[3] = 0;
        return;
    }
    int e;
    const double m = std::frexp(v, &e) * 256.0 / v;
    out[0] = static_cast<unsigned char>(std::max(0.0, r) * m);
    out[1] = static_cast<unsigned char>(std::max(0.0, g) * m);
    out[2] = static_cast<unsigned char>(std::max(0.0, b) * m);
    out[3] = static_cast<unsigned char>(e + 128);
}

void fromRgbe(const unsigned char* in, double* rgb) {
    if (in[3] == 0) {
        rgb[0] = rgb[1] = rgb[2] = 0;
        return;
    }
    const double f = std::ldexp(1.0, int(in[3]) - (128 + 8));
    for (int c = 0; c < 3; ++c) rgb[c] = (in[c] + 0.5) * f;
}

/// One scanline's four planes in Radiance's run-length code: runs of 3-127 equal bytes as
/// (128 + n, byte), other stretches as (n, bytes...), n <= 128.
void encodeScanline(const std::vector<unsigned char>& rgbe, int width, std::string* out) {
    out->push_back(2), out->push_back(2);
    out->push_back(static_cast<char>(width >> 8)), out->push_back(static_cast<char>(width & 255));
    std::vector<unsigned char> plane(static_cast<size_t>(width));
    for (int c = 0; c < 4; ++c) {
        for (int x = 0; x < width; ++x) plane[x] = rgbe[4 * x + c];
        int x = 0;
        while (x < width) {
            int run = 1;
            while (x + run < width && run < 127 && plane[x + run] == plane[x]) ++run;
            if (run >= 3) {
                out->push_back(static_cast<char>(128 + run));
                out->push_back(static_cast<char>(plane[x]));
                x += run;
                continue;
            }
            // A literal stretch up to the next run of three (or 128 bytes).
            int n = 0;
            while (x + n < width && n < 128) {
                if (x + n + 2 < width && plane[x + n] == plane[x + n + 1] &&
                    plane[x + n] == plane[x + n + 2])
                    break;
                ++n;
            }
            out->push_back(static_cast<char>(n));
            for (int k = 0; k < n; ++k) out->push_back(static_cast<char>(plane[x + k]));
            x += n;
        }
    }
}

std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

}  // namespace

std::string radianceViewLine(const RadianceView& v) {
    std::ostringstream s;
    s << "VIEW= -vt" << v.type << " -vp " << num(v.vp.x) << " " << num(v.vp.y) << " " << num(v.vp.z)
      << " -vd " << num(v.vd.x) << " " << num(v.vd.y) << " " << num(v.vd.z) << " -vu "
      << num(v.vu.x) << " " << num(v.vu.y) << " " << num(v.vu.z) << " -vh " << num(v.vh) << " -vv "
      << num(v.vv) << " -vo 0 -va 0 -vs 0 -vl 0";
    return s.str();
}

RadianceView parseRadianceView(const std::string& options, const std::string& label,
                               RadianceView v) {
    std::istringstream in(options);
    std::vector<std::string> t;
    for (std::string w; in >> w;) t.push_back(w);
    const auto fail = [&](const std::string& what) -> void {
        throw InputError(label + ": VIEW: " + what);
    };
    const auto numbers = [&](size_t& i, int n, double* out) {
        for (int k = 0; k < n; ++k) {
            if (i + 1 >= t.size())
                fail("option " + t[i - k] + " needs " + std::to_string(n) + " numbers");
            char* end = nullptr;
            out[k] = std::strtod(t[++i].c_str(), &end);
            if (*end != '\0' || !std::isfinite(out[k]))
                fail("expected a number after " + t[i - 1 - k] + ", found '" + t[i] + "'");
        }
    };
    for (size_t i = 0; i < t.size(); ++i) {
        const std::string& o = t[i];
        double x[3];
        if (o.rfind("-vt", 0) == 0 && o.size() == 4) {
            v.type = o[3];
            if (std::string("vlcahs").find(v.type) == std::string::npos)
                fail("unknown view type " + o);
        } else if (o == "-vp" || o == "-vd" || o == "-vu") {
            numbers(i, 3, x);
            (o == "-vp" ? v.vp : (o == "-vd" ? v.vd : v.vu)) = {x[0], x[1], x[2]};
        } else if (o == "-vh" || o == "-vv" || o == "-vo" || o == "-va" || o == "-vs" ||
                   o == "-vl") {
            numbers(i, 1, x);
            if (o == "-vh") v.vh = x[0];
            if (o == "-vv") v.vv = x[0];
        } else if (o.rfind("-v", 0) != 0 && i == 0) {
            continue;  // the program that wrote it ("rpict", "rvu"): Radiance allows it first
        } else {
            fail("unknown option '" + o + "'");
        }
    }
    return v;
}

void writeRadianceHdr(const std::string& path, const Film& film, const ExrAttributes& attrs,
                      const std::optional<RadianceView>& view) {
    const int w = film.width(), h = film.height();
    std::string out = "#?RADIANCE\nSOFTWARE= imphoton\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1\n";
    if (view) out += radianceViewLine(*view) + "\n";
    for (const auto& [k, v] : attrs.strings) {
        if (k == "imphoton:units") continue;  // the picture's units are Radiance's
        std::string value = v;
        std::replace(value.begin(), value.end(), '\n', ' ');
        out += k + "=" + value + "\n";
    }
    for (const auto& [k, v] : attrs.numbers) out += k + "=" + num(v) + "\n";
    out += "\n-Y " + std::to_string(h) + " +X " + std::to_string(w) + "\n";
    std::vector<unsigned char> line(4 * static_cast<size_t>(w));
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const size_t i = static_cast<size_t>(y) * w + x;
            const Rgb c = film.mean(i);
            const double Y = film.meanY(i);
            double r = std::max(0.0, double(c.r)), g = std::max(0.0, double(c.g)),
                   b = std::max(0.0, double(c.b));
            const double yr = radianceLuminance(r, g, b);
            // Radiance's luminance of the pixel = imphoton's Y; grey where RGB says nothing.
            if (yr > 0 && Y > 0) {
                const double s = Y / yr;
                r *= s, g *= s, b *= s;
            } else {
                r = g = b = std::max(0.0, Y) / kRadianceEfficacy;
            }
            toRgbe(r, g, b, &line[4 * static_cast<size_t>(x)]);
        }
        if (w >= kMinRle && w <= kMaxRle)
            encodeScanline(line, w, &out);
        else
            out.append(reinterpret_cast<const char*>(line.data()), line.size());
    }
    writeTextFileAtomically(path, out, "Radiance picture");
}

namespace {

// One scanline's RGBE bytes into `line` (4 per pixel), run-length encoded or flat, from
// bytes[*pos] on.
void readScanline(const std::string& bytes, size_t* pos, int y, const std::string& label,
                  std::vector<unsigned char>* line) {
    const int w = static_cast<int>(line->size() / 4);
    const auto fail = [&](const std::string& what) { throw InputError(label + ": " + what); };
    const auto byte = [&]() -> unsigned char {
        if (*pos >= bytes.size()) fail("the pixels end early (truncated file)");
        return static_cast<unsigned char>(bytes[(*pos)++]);
    };
    size_t& p = *pos;
    const bool rle = w >= kMinRle && w <= kMaxRle && p + 4 <= bytes.size() && bytes[p] == 2 &&
                     bytes[p + 1] == 2 && !(bytes[p + 2] & 0x80);
    if (!rle) {
        for (auto& b : *line) b = byte();
        return;
    }
    p += 2;
    const int lw = (byte() << 8) | byte();
    if (lw != w) fail("scanline " + std::to_string(y) + " has the wrong length");
    for (int c = 0; c < 4; ++c)
        for (int x = 0; x < w;) {
            int count = byte();
            if (count > 128) {
                count -= 128;
                if (x + count > w) fail("a run overruns scanline " + std::to_string(y));
                const unsigned char v = byte();
                for (int k = 0; k < count; ++k) (*line)[4 * static_cast<size_t>(x++) + c] = v;
            } else {
                if (count == 0 || x + count > w)
                    fail("bad run length in scanline " + std::to_string(y));
                for (int k = 0; k < count; ++k) (*line)[4 * static_cast<size_t>(x++) + c] = byte();
            }
        }
}

// A VIEW line's projection and field of view as the attributes an EXR of imphoton's carries.
void setViewAttributes(const RadianceView& view, ExrLuminance* img) {
    if (view.type == 'v') {
        img->attrs.strings["imphoton:projection"] = "perspective";
    } else if (view.type == 'a') {
        img->attrs.strings["imphoton:projection"] = "equidistant";
    } else {
        img->attrs.strings["imphoton:projection"] =
            std::string("radiance -vt") + view.type + " (not read by imphoton)";
    }
    if (view.vv > 0) img->attrs.numbers["imphoton:fov_deg"] = view.vv;
}

}  // namespace

ExrLuminance readRadianceHdrFromMemory(const std::string& bytes, const std::string& label) {
    size_t pos = 0;
    const auto fail = [&](const std::string& what) -> void {
        throw InputError(label + ": " + what);
    };
    const auto nextLine = [&]() {
        const size_t e = bytes.find('\n', pos);
        if (e == std::string::npos) fail("the header does not end (no resolution line)");
        std::string l = bytes.substr(pos, e - pos);
        pos = e + 1;
        return l;
    };
    std::string first = nextLine();
    if (first != "#?RADIANCE" && first != "#?RGBE")
        fail("not a Radiance picture (its first line is not #?RADIANCE)");
    ExrLuminance img;
    double exposure = 1;
    std::optional<RadianceView> view;
    for (;;) {
        const std::string l = nextLine();
        if (l.empty()) break;
        if (l.rfind("FORMAT=", 0) == 0) {
            std::string f = l.substr(7);
            f.erase(std::remove_if(f.begin(), f.end(), ::isspace), f.end());
            if (f != "32-bit_rle_rgbe")
                fail("format '" + f + "' is not 32-bit_rle_rgbe (XYZE pictures are not read)");
        } else if (l.rfind("EXPOSURE=", 0) == 0) {
            char* end = nullptr;
            const double e = std::strtod(l.c_str() + 9, &end);
            if (!(e > 0) || !std::isfinite(e)) fail("bad EXPOSURE line '" + l + "'");
            exposure *= e;  // Radiance multiplies successive exposures
        } else if (l.rfind("VIEW=", 0) == 0) {
            // Options on later lines override those before.
            view = parseRadianceView(l.substr(5), label, view.value_or(RadianceView{}));
        } else if (l.rfind("imphoton:", 0) == 0 && l.find('=') != std::string::npos) {
            const std::string k = l.substr(0, l.find('=')), v = l.substr(l.find('=') + 1);
            char* end = nullptr;
            const double d = std::strtod(v.c_str(), &end);
            if (!v.empty() && *end == '\0' && std::isfinite(d))
                img.attrs.numbers[k] = d;
            else
                img.attrs.strings[k] = v;
        }
    }
    const std::string res = nextLine();
    int w = 0, h = 0;
    char ys = 0, xs = 0, ya = 0, xa = 0;
    if (std::sscanf(res.c_str(), "%c%c %d %c%c %d", &ys, &ya, &h, &xs, &xa, &w) != 6 || ys != '-' ||
        ya != 'Y' || xs != '+' || xa != 'X')
        fail("resolution line '" + res + "' is not '-Y H +X W' (other orientations are not read)");
    if (w <= 0 || h <= 0 || int64_t{w} * h > kMaxExrPixels)
        fail("picture size " + std::to_string(w) + " x " + std::to_string(h) + " is out of range");
    // The fewest bytes the scanlines can take (runs of 127 in every plane): a header that
    // promises more pixels than the file can hold is refused before anything is allocated.
    const bool rleWidth = w >= kMinRle && w <= kMaxRle;
    const double minLine = rleWidth ? 4.0 + 8.0 * std::ceil(w / 127.0) : 4.0 * w;
    if (static_cast<double>(bytes.size() - pos) < minLine * h)
        fail("the pixels end early (truncated file)");
    img.width = w, img.height = h;
    const size_t n = static_cast<size_t>(w) * h;
    img.Y.resize(n);
    img.rgb.resize(n);
    std::vector<unsigned char> line(4 * static_cast<size_t>(w));
    for (int y = 0; y < h; ++y) {
        readScanline(bytes, &pos, y, label, &line);
        for (int x = 0; x < w; ++x) {
            double rgb[3];
            fromRgbe(&line[4 * static_cast<size_t>(x)], rgb);
            const size_t i = static_cast<size_t>(y) * w + x;
            const double s = kRadianceEfficacy / exposure;
            img.rgb[i] = Rgb(float(rgb[0] * s), float(rgb[1] * s), float(rgb[2] * s));
            img.Y[i] = static_cast<float>(radianceLuminance(rgb[0], rgb[1], rgb[2]) / exposure);
        }
    }
    if (view) setViewAttributes(*view, &img);
    return img;
}

std::optional<RadianceView> radianceView(const CameraDesc& c) {
    RadianceView v;
    v.vp = c.position;
    const Vec3d d = c.lookAt - c.position;
    const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    v.vd = {d.x / len, d.y / len, d.z / len};
    v.vu = c.up;
    const double aspect = static_cast<double>(c.width) / c.height;
    if (c.type == CameraType::Perspective) {
        v.type = 'v';
        v.vv = c.fovDeg;
        v.vh = 2 * std::atan(std::tan(c.fovDeg * kRadPerDeg / 2) * aspect) / kRadPerDeg;
    } else if (c.projection == FisheyeProjection::Equidistant) {
        // The image circle spans the shorter side; the angle grows linearly across.
        v.type = 'a';
        v.vv = c.fovDeg * std::max(1.0, 1 / aspect);
        v.vh = c.fovDeg * std::max(1.0, aspect);
    } else {
        return std::nullopt;  // Radiance has no equisolid fisheye
    }
    return v;
}

ExrLuminance readRadianceHdr(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError(path + ": cannot open the Radiance picture");
    std::ostringstream s;
    s << f.rdbuf();
    return readRadianceHdrFromMemory(s.str(), path);
}

ExrLuminance readLuminanceImage(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".hdr" || ext == ".pic") return readRadianceHdr(path);
    return readExrLuminance(path);
}

}  // namespace imphoton::io

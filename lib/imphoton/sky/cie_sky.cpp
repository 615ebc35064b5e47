#include "imphoton/sky/cie_sky.h"

#include <cmath>
#include <numbers>
#include <string>

#include "imphoton/core/error.h"

namespace imphoton::sky {

namespace {
constexpr double kPi = std::numbers::pi;

// ISO 15469:2004 (CIE S 011/E:2003) Table 1: a, b, c, d, e of the 15 standard skies.
constexpr CieSkyParameters kTypes[15] = {
    {4.0, -0.70, 0, -1.0, 0},      {4.0, -0.70, 2, -1.5, 0.15},   {1.1, -0.8, 0, -1.0, 0},
    {1.1, -0.8, 2, -1.5, 0.15},    {0, -1.0, 0, -1.0, 0},         {0, -1.0, 2, -1.5, 0.15},
    {0, -1.0, 5, -2.5, 0.30},      {0, -1.0, 10, -3.0, 0.45},     {-1.0, -0.55, 2, -1.5, 0.15},
    {-1.0, -0.55, 5, -2.5, 0.30},  {-1.0, -0.55, 10, -3.0, 0.45}, {-1.0, -0.32, 10, -3.0, 0.45},
    {-1.0, -0.32, 16, -3.0, 0.30}, {-1.0, -0.15, 16, -3.0, 0.30}, {-1.0, -0.15, 24, -2.8, 0.15}};

double gradation(const CieSkyParameters& p, double cosZ) {
    if (cosZ <= 0) return 1.0;  // limit at the horizon for b < 0
    return 1.0 + p.a * std::exp(p.b / cosZ);
}
double indicatrix(const CieSkyParameters& p, double chi) {
    const double c = std::cos(chi);
    return 1.0 + p.c * (std::exp(p.d * chi) - std::exp(p.d * kPi / 2)) + p.e * c * c;
}
}  // namespace

int cieSkyTypeFromName(const std::string& name) {
    if (name == "cie-clear") return 12;
    if (name == "cie-overcast") return 1;
    if (name == "cie-intermediate") return 7;
    if (name.rfind("cie-type-", 0) == 0) {
        int type = 0;
        try {
            size_t used = 0;
            type = std::stoi(name.substr(9), &used);
            if (used != name.size() - 9) type = 0;
        } catch (...) {
            type = 0;
        }
        if (type < 1 || type > 15) throw InputError("CIE sky types are 1..15, got '" + name + "'");
        return type;
    }
    throw InputError("unknown sky '" + name +
                     "' (expected cie-clear, cie-overcast, cie-intermediate or cie-type-N)");
}

SkyCondition skyConditionOfCieType(int type) {
    return type <= 5    ? SkyCondition::Overcast
           : type <= 10 ? SkyCondition::PartlyCloudy
                        : SkyCondition::Clear;
}

CieSkyParameters cieSkyParameters(int type) {
    if (type < 1 || type > 15)
        throw InputError("CIE sky type " + std::to_string(type) + " does not exist (1..15)");
    return kTypes[type - 1];
}

double cieRelativeLuminance(const CieSkyParameters& p, Vec3d w, Vec3d sun) {
    if (w.z <= 0) return 0.0;
    const double chi = std::acos(std::clamp(dot(w, sun), -1.0, 1.0));
    const double zs = std::acos(std::clamp(sun.z, -1.0, 1.0));
    return indicatrix(p, chi) * gradation(p, w.z) / (indicatrix(p, zs) * gradation(p, 1.0));
}

ImageRgb makeCieSkyImage(int type, Vec3d sunEnu, double diffuseHorizontalLx, int width, int height,
                         double groundLuminance) {
    const CieSkyParameters p = cieSkyParameters(type);
    const Vec3d sun = normalize(sunEnu);
    ImageRgb img;
    img.width = width;
    img.height = height;
    img.pixels.resize(static_cast<size_t>(width) * height);
    std::vector<double> rel(img.pixels.size());
    double e = 0;
    for (int y = 0; y < height; ++y) {
        const double theta = kPi * (y + 0.5) / height;
        const double cosMid = std::cos(theta);
        for (int x = 0; x < width; ++x) {
            const double phi = 2 * kPi * (x + 0.5) / width;
            const Vec3d w{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), cosMid};
            const double l = cieRelativeLuminance(p, w, sun);
            rel[static_cast<size_t>(y) * width + x] = l;
            // Horizontal illuminance of a constant-luminance pixel: L times the exact integral of
            // cos over its solid angle, so that the rendered (piecewise-constant) sky gives
            // exactly diffuseHorizontalLx.
            const double c0 = std::cos(kPi * y / height), c1 = std::cos(kPi * (y + 1) / height);
            const double cosInt =
                c0 > 0 ? 0.5 * (c0 * c0 - std::max(0.0, c1) * std::max(0.0, c1)) * 2 * kPi / width
                       : 0;
            e += l * cosInt;
        }
    }
    const double scale = e > 0 ? diffuseHorizontalLx / e : 0;
    for (size_t i = 0; i < rel.size(); ++i) {
        const bool below = std::cos(kPi * (static_cast<double>(i / width) + 0.5) / height) < 0;
        img.pixels[i] = Rgb(static_cast<float>(below ? groundLuminance : rel[i] * scale));
    }
    return img;
}

double cieZenithToHorizontal(int type, double sunAltitudeDeg) {
    const CieSkyParameters p = cieSkyParameters(type);
    const double alt = sunAltitudeDeg * kPi / 180;
    const Vec3d sun{std::cos(alt), 0, std::sin(alt)};
    // Midpoint quadrature over 180 x 360 cells of the upper hemisphere (converged to ~1e-4).
    double dv = 0;
    const int nz = 180, na = 360;
    for (int i = 0; i < nz; ++i) {
        const double z = (i + 0.5) * (kPi / 2) / nz;
        for (int j = 0; j < na; ++j) {
            const double a = (j + 0.5) * 2 * kPi / na;
            const Vec3d w{std::sin(z) * std::cos(a), std::sin(z) * std::sin(a), std::cos(z)};
            dv += cieRelativeLuminance(p, w, sun) * std::cos(z) * std::sin(z) * (kPi / 2 / nz) *
                  (2 * kPi / na);
        }
    }
    return 1.0 / dv;  // L / L_z = 1 at the zenith, so L_z / D_v = 1 / integral
}

}  // namespace imphoton::sky

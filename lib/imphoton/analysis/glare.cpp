#include "imphoton/analysis/glare.h"

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "imphoton/core/error.h"
#include "imphoton/core/math.h"

namespace imphoton::analysis {

double positionIndex(Vec3d d) {
    const double sigma = std::acos(std::clamp(d.z, -1.0, 1.0)) * kDegPerRad;
    double p;
    if (d.y >= 0) {
        // Guth: tau = angle between the vertical plane through the line of sight and the plane
        // through the line of sight and the source.
        const double tau = std::atan2(std::fabs(d.x), d.y) * kDegPerRad;
        p = std::exp((35.2 - 0.31889 * tau - 1.22 * std::exp(-2.0 * tau / 9.0)) * 1e-3 * sigma +
                     (21.0 + 0.26667 * tau - 0.002963 * tau * tau) * 1e-5 * sigma * sigma);
    } else {
        // Iwata, below the line of sight (CIE 2010 / Kikuchi transform, as in evalglare).
        const double tau = std::atan2(std::fabs(d.x), -d.y);
        const double beta = std::atan(std::tan(sigma / kDegPerRad) *
                                      std::sqrt(1.0 + 0.3225 * std::cos(tau) * std::cos(tau))) *
                            kDegPerRad;
        p = std::exp(6.49e-3 * beta + 21.0e-5 * beta * beta);
    }
    return std::min(p, 16.0);
}

double veilingFactor(double t, double age, double p) {
    t = std::clamp(t, 0.1, 100.0);
    const double ageTerm = 1.0 + std::pow(age / 62.5, 4);
    return 10.0 / (t * t * t) + (5.0 / (t * t) + 0.1 * p / t) * ageTerm + 0.0025 * p;
}

double dgpFrom(double ev, double s) {
    double dgp = 5.87e-5 * ev + 9.18e-2 * std::log10(1.0 + s) + 0.16;
    if (ev < 1000) dgp *= std::exp(0.024 * ev - 4.0) / (1.0 + std::exp(0.024 * ev - 4.0));
    return std::min(dgp, 1.0);
}

double eyeIlluminanceStdErr(const LuminanceImage& se, const GlareOptions& opt) {
    const FisheyeGeometry geo(opt.projection, opt.fovDeg, se.width, se.height);
    double var = 0;
    for (int y = 0; y < se.height; ++y)
        for (int x = 0; x < se.width; ++x) {
            if (!geo.inside(x, y)) continue;
            const double e = static_cast<double>(se.Y[static_cast<size_t>(y) * se.width + x]) *
                             std::max(0.0, std::cos(geo.theta(x, y))) * geo.solidAngle(x, y);
            var += e * e;
        }
    return std::sqrt(var);
}

namespace {

// The task zone's mean luminance (cd/m²), by solid angle over the pixels inside it.
double taskZoneLuminance(const LuminanceImage& img, const FisheyeGeometry& geo,
                         const GlareOptions& opt) {
    double sum = 0, om = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const double dx = x + 0.5 - opt.taskX, dy = y + 0.5 - opt.taskY;
            if (dx * dx + dy * dy > opt.taskRadiusPx * opt.taskRadiusPx || !geo.inside(x, y))
                continue;
            const double w = geo.solidAngle(x, y);
            sum += double{img.Y[static_cast<size_t>(y) * img.width + x]} * w;
            om += w;
        }
    if (om <= 0) throw InputError("glare: the task zone lies outside the image circle");
    return sum / om;
}

// The glare sources among the pixels: those above the threshold, merged into 8-connected
// components; their direct eye illuminance and veiling luminance added to r.
void addPixelSources(const LuminanceImage& img, const FisheyeGeometry& geo, const GlareOptions& opt,
                     GlareResult* out) {
    GlareResult& r = *out;
    cv::Mat mask(img.height, img.width, CV_8U, cv::Scalar(0));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            if (geo.inside(x, y) &&
                double{img.Y[static_cast<size_t>(y) * img.width + x]} > r.thresholdCdM2)
                mask.at<uint8_t>(y, x) = 255;
    cv::Mat labels;
    const int n = cv::connectedComponents(mask, labels, 8, CV_32S);
    std::vector<double> sumL(n, 0), sumOm(n, 0);
    std::vector<Vec3d> dir(n, Vec3d{});
    std::vector<int> count(n, 0);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const int k = labels.at<int>(y, x);
            if (k == 0) continue;
            const double om = geo.solidAngle(x, y);
            const double l = img.Y[static_cast<size_t>(y) * img.width + x];
            const Vec3d d = geo.direction(x, y);
            sumL[k] += l * om;
            sumOm[k] += om;
            dir[k] = dir[k] + d * (l * om);
            ++count[k];
            r.directEvLx += l * std::max(0.0, d.z) * om;
            r.veilingLuminanceCdM2 +=
                l * std::max(0.0, d.z) * om *
                veilingFactor(std::acos(std::clamp(d.z, -1.0, 1.0)) * kDegPerRad, opt.ageYears,
                              opt.pigmentation);
        }
    for (int k = 1; k < n; ++k) {
        GlareSource s;
        s.solidAngleSr = sumOm[k];
        s.luminanceCdM2 = sumL[k] / sumOm[k];
        s.direction = normalize(dir[k]);
        s.positionIndex = positionIndex(s.direction);
        s.pixels = count[k];
        r.sources.push_back(s);
    }
}

// DGP, UGR and DGI from the sources, the eye illuminance and the background.
void setGlareIndices(GlareResult* out) {
    GlareResult& r = *out;
    double sDgp = 0, sUgr = 0, sDgi = 0;
    for (const GlareSource& s : r.sources) {
        const double p2 = s.positionIndex * s.positionIndex;
        sDgp += s.luminanceCdM2 * s.luminanceCdM2 * s.solidAngleSr / (std::pow(r.evLx, 1.87) * p2);
        sUgr += s.luminanceCdM2 * s.luminanceCdM2 * s.solidAngleSr / p2;
        const double bigOmega = s.solidAngleSr / p2;
        sDgi += 0.478 * std::pow(s.luminanceCdM2, 1.6) * std::pow(bigOmega, 0.8) /
                (r.backgroundCdM2 + 0.07 * std::sqrt(s.solidAngleSr) * s.luminanceCdM2);
    }
    r.dgp = dgpFrom(r.evLx, r.evLx > 0 ? sDgp : 0);
    // No source: UGR and DGI are undefined; evalglare reports 0.
    r.ugr = r.sources.empty() || r.backgroundCdM2 <= 0
                ? 0
                : 8.0 * std::log10(0.25 / r.backgroundCdM2 * sUgr);
    r.dgi = r.sources.empty() || sDgi <= 0 ? 0 : 10.0 * std::log10(sDgi);
}

}  // namespace

GlareResult analyseGlare(const LuminanceImage& img, const GlareOptions& opt) {
    if (img.width <= 0 || img.height <= 0 ||
        img.Y.size() != static_cast<size_t>(img.width) * img.height)
        throw InputError("glare: empty image");
    if (!(opt.fovDeg > 0 && opt.fovDeg <= 360))
        throw InputError("glare: fov_deg must be in (0, 360]");
    if (!(opt.ageYears > 0 && opt.ageYears < 120))
        throw InputError("glare: age must be in (0, 120) years");
    const FisheyeGeometry geo(opt.projection, opt.fovDeg, img.width, img.height);
    GlareResult r;
    double meanL = 0, omegaSum = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const double l = img.Y[static_cast<size_t>(y) * img.width + x];
            if (!std::isfinite(l) || l < 0)
                throw InputError("glare: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                                 ") has a negative or non-finite luminance");
            if (!geo.inside(x, y)) continue;
            const double om = geo.solidAngle(x, y);
            const double ct = std::cos(geo.theta(x, y));
            r.evLx += l * std::max(0.0, ct) * om;
            meanL += l * om;
            omegaSum += om;
        }
    std::vector<DiscSource> discs;
    for (size_t i = 0; i < opt.discs.size(); ++i) {
        DiscSource d = opt.discs[i];
        if (!(std::isfinite(d.luminanceCdM2) && d.luminanceCdM2 >= 0 &&
              std::isfinite(d.solidAngleSr) && d.solidAngleSr >= 0 && length(d.direction) > 0))
            throw InputError("glare: disc source " + std::to_string(i) +
                             " needs a direction, and a finite luminance and solid angle >= 0");
        d.direction = normalize(d.direction);
        const double theta = std::acos(std::clamp(d.direction.z, -1.0, 1.0)) * kDegPerRad;
        if (theta > 0.5 * opt.fovDeg || d.luminanceCdM2 * d.solidAngleSr <= 0) continue;
        const double e = d.luminanceCdM2 * d.solidAngleSr * std::max(0.0, d.direction.z);
        r.evLx += e;
        r.directEvLx += e;
        r.veilingLuminanceCdM2 += e * veilingFactor(theta, opt.ageYears, opt.pigmentation);
        meanL += d.luminanceCdM2 * d.solidAngleSr;
        discs.push_back(d);
    }
    meanL /= omegaSum;
    r.thresholdCdM2 = opt.thresholdFactor > 0 ? opt.thresholdFactor * meanL : opt.thresholdCdM2;
    if (opt.hasTaskZone) {
        if (!(opt.taskRadiusPx > 0))
            throw InputError("glare: the task zone's radius must be > 0 pixels");
        r.taskLuminanceCdM2 = taskZoneLuminance(img, geo, opt);
        r.thresholdCdM2 =
            (opt.thresholdFactor > 0 ? opt.thresholdFactor : 5.0) * r.taskLuminanceCdM2;
    }

    addPixelSources(img, geo, opt, &r);
    for (const DiscSource& d : discs) {
        GlareSource s;
        s.solidAngleSr = d.solidAngleSr;
        s.luminanceCdM2 = d.luminanceCdM2;
        s.direction = d.direction;
        s.positionIndex = positionIndex(d.direction);
        r.sources.push_back(s);
    }
    r.backgroundCdM2 = (r.evLx - r.directEvLx) / std::numbers::pi;
    setGlareIndices(&r);
    return r;
}

}  // namespace imphoton::analysis

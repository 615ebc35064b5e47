#include "imphoton/hud/hud_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "imphoton/analysis/visibility.h"
#include "imphoton/core/error.h"

namespace imphoton::hud {

namespace {

// Below this adaptation luminance Adrian's model is extrapolated far outside its data; the
// floor keeps the threshold finite for a scene without any environment light.
constexpr double kMinAdaptation = 1e-4;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

RegionLuminance regionMean(const std::vector<float>& Y, const std::vector<float>& se,
                           const std::vector<uint8_t>& mask) {
    RegionLuminance r;
    double sum = 0, var = 0;
    for (size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i]) continue;
        sum += double{Y[i]};
        var += double{se[i]} * double{se[i]};
        ++r.pixels;
    }
    if (r.pixels == 0) return r;
    r.mean = sum / r.pixels;
    r.standardError = std::sqrt(var) / r.pixels;
    return r;
}

double maskMean(const std::vector<float>& v, const std::vector<uint8_t>& mask) {
    double s = 0;
    int n = 0;
    for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i]) s += double{v[i]}, ++n;
    return n ? s / n : 0;
}

double vl(double target, double background, double arcmin, const Observer& o) {
    analysis::VisibilityParams p;
    p.targetArcmin = std::max(arcmin, 0.1);
    p.backgroundCdM2 = std::max(background, kMinAdaptation);
    p.ageYears = o.ageYears;
    p.exposureS = o.exposureS;
    p.k = o.k;
    p.negativeContrast = target < background;
    return std::abs(target - background) / analysis::thresholdDeltaL(p);
}

// Smallest x in [lo, hi] (log scale) with pred(x) true, for a predicate false below and true
// above some point; none if pred(hi) is false; lo if pred(lo).
template <class Pred>
std::optional<double> firstTrue(double lo, double hi, Pred pred) {
    if (!pred(hi)) return std::nullopt;
    if (pred(lo)) return lo;
    double a = std::log(lo), b = std::log(hi);
    for (int i = 0; i < 80; ++i) {
        const double m = 0.5 * (a + b);
        (pred(std::exp(m)) ? b : a) = m;
    }
    return std::exp(b);
}

}  // namespace

HudMetrics measureHud(const std::vector<float>& Y, const std::vector<float>& stderrY,
                      const HudRegions& regions, const HudParams& params, double veilingCdM2,
                      const Observer& observer, const Criteria& criteria) {
    const size_t n = static_cast<size_t>(regions.width) * regions.height;
    if (Y.size() != n || stderrY.size() != n)
        throw InputError("hud metrics: the image is not the size of the regions");
    HudMetrics m;
    m.symbol = regionMean(Y, stderrY, regions.symbol);
    m.spot = regionMean(Y, stderrY, regions.spot);
    m.background = regionMean(Y, stderrY, regions.background);
    if (m.symbol.pixels == 0 || m.spot.pixels == 0 || m.background.pixels == 0)
        throw InputError(
            "hud metrics: the view shows no symbol, spot or background pixels "
            "(is the virtual image in the view?)");
    m.veilingCdM2 = veilingCdM2;
    const double black = 1.0 / params.contrastRatio;
    m.symbolPerLed = maskMean(regions.chainFactor, regions.symbol);
    m.spotPerLed = maskMean(regions.chainFactor, regions.spot) * black;

    const double led0 = params.ledLuminance;
    // The environment's share of symbol and spot: what is left without the LED's light. It
    // cannot be negative; where the world adds nearly nothing (the environment off) the
    // render's noise can make the difference so, and extrapolated to a dim LED it would
    // darken the symbol below zero.
    const double bSym = std::max(0.0, m.symbol.mean - m.symbolPerLed * led0);
    const double bSpot = std::max(0.0, m.spot.mean - m.spotPerLed * led0);
    const double lBg = m.background.mean + veilingCdM2;
    // Symbol: seen against its surround, the spot. The model a * L_LED + b reproduces the
    // measured means at the rendered LED luminance by construction (but for that clamp).
    auto symbolAt = [&](double led) { return m.symbolPerLed * led + bSym + veilingCdM2; };
    auto spotAt = [&](double led) { return m.spotPerLed * led + bSpot + veilingCdM2; };
    auto symbolCrAt = [&](double led) {
        const double lp = spotAt(led);
        return lp > 0 ? symbolAt(led) / lp : kInfinity;
    };
    auto symbolVlAt = [&](double led) {
        return vl(symbolAt(led), spotAt(led), regions.symbolArcmin, observer);
    };
    // Spot: its increment over the world behind it is the backlight's leak through the black
    // pixels, a_spot * L_LED, seen against the world around it. (Comparing the spot region
    // with the ring directly would measure the world's own non-uniformity instead.)
    auto spotVlAt = [&](double led) {
        return vl(lBg + m.spotPerLed * led, lBg, regions.spotArcmin, observer);
    };
    auto symbolOk = [&](double led) {
        return symbolCrAt(led) >= criteria.symbolMinContrastRatio &&
               symbolVlAt(led) >= criteria.symbolMinVl;
    };
    auto spotSeen = [&](double led) { return spotVlAt(led) >= criteria.spotMaxVl; };

    if (spotAt(led0) > 0) m.symbolContrastRatio = symbolCrAt(led0);
    if (lBg > 0) m.spotContrastRatio = (lBg + m.spotPerLed * led0) / lBg;
    m.symbolVl = symbolVlAt(led0);
    m.spotVl = spotVlAt(led0);
    m.symbolPasses = symbolOk(led0);
    m.spotNoticed = spotSeen(led0);
    m.ledMinForSymbol = firstTrue(1e-3, 1e7, symbolOk);
    m.ledMaxForSpot = firstTrue(1e-3, 1e7, spotSeen);
    return m;
}

}  // namespace imphoton::hud

#include "imphoton/sun/sunload_estimators.h"

#include "imphoton/sun/sunload_map.h"

namespace imphoton::sun {

namespace {

const SunloadEstimator kPhotons{
    "photons", "caustic photons from the sun, aimed at the dashboard opening",
    [](const Scene& scene, const HudLcd& h, Vec3 toSun, const LoadSettings& s, uint64_t stream,
       uint64_t first, uint64_t count) {
        return traceSunOnReceiver(scene, h.lcd, h.aim, toSun, s, stream, first, count);
    }};

const SunloadEstimator kPathTracing{
    "pt",
    "path tracing from the LCD, which must find the solar disc by chance: a reference for "
    "comparison",
    [](const Scene& scene, const HudLcd& h, Vec3 toSun, const LoadSettings& s, uint64_t stream,
       uint64_t first, uint64_t count) {
        return traceSunOnReceiverByPathTracing(scene, h.lcd, toSun, s, stream, first, count);
    }};

}  // namespace

const std::vector<const SunloadEstimator*>& sunloadEstimators() {
    static const std::vector<const SunloadEstimator*> all = {&kPhotons, &kPathTracing};
    return all;
}

const SunloadEstimator* findSunloadEstimator(std::string_view name) {
    for (const SunloadEstimator* e : sunloadEstimators())
        if (e->name == name) return e;
    return nullptr;
}

std::vector<std::string> sunloadEstimatorNames() {
    std::vector<std::string> names;
    for (const SunloadEstimator* e : sunloadEstimators()) names.emplace_back(e->name);
    return names;
}

}  // namespace imphoton::sun

#pragma once
// The estimators of the sun's flux on the HUD's LCD that a sun-load map can run, listed by
// name as the renderer's methods are (render/method_registry.h): the command line's --method,
// its help and its check, the map's loop and its JSON ask this list; none compares names.
// They are not image integrators (each tallies one receiver's bins for one sun direction), so
// they have a list of their own beside the renderer's.
#include <string>
#include <string_view>
#include <vector>

#include "imphoton/sun/sunload.h"

namespace imphoton::sun {

struct HudLcd;

struct SunloadEstimator {
    std::string_view name;         ///< as on the command line: "photons"
    std::string_view description;  ///< for --help
    /// `count` samples from sample `first` of stream `stream`, the sun toward `toSun`.
    ReceiverTally (*trace)(const Scene& scene, const HudLcd& lcd, Vec3 toSun, const LoadSettings& s,
                           uint64_t stream, uint64_t first, uint64_t count);
};

/// Every estimator, the default first.
const std::vector<const SunloadEstimator*>& sunloadEstimators();
/// The estimator of that name; nullptr for an unknown one.
const SunloadEstimator* findSunloadEstimator(std::string_view name);
/// Every estimator's name, in the list's order.
std::vector<std::string> sunloadEstimatorNames();

}  // namespace imphoton::sun

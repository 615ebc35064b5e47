#pragma once
// A study file: a base scene and a list of conditions, each a set of parameter overrides on
// the base scene's JSON ("hud.pgu.led_luminance": 200, "environment.sky": "cie-overcast",
// "objects[3].material": "grass"; null removes a key, e.g. "environment": null switches the
// environment channel off). Also the observer and the pass/fail criteria of the HUD metrics.
//
//   {"base": "hud.json", "time": 20,
//    "observer": {"age": 23, "exposure_s": 2, "k": 1, "sunglasses": false},
//    "criteria": {"symbol_min_contrast_ratio": 1.5, "symbol_min_vl": 7, "spot_max_vl": 1},
//    "glare": {"fisheye_size": 96, "time_fraction": 0.2},
//    "conditions": [{"name": "night, 200 cd/m²", "set": {"hud.pgu.led_luminance": 200}},
//                   {"name": "low sun ahead", "set": {...}, "expect": {"sun_in_view": true}}]}
#include <optional>
#include <string>
#include <vector>

#include "imphoton/hud/hud_metrics.h"

namespace imphoton::study {

struct StudyCondition {
    std::string name;
    std::string sceneText;  ///< the base scene with the overrides applied (JSON)
    std::string label;      ///< for messages: "study.json: conditions[2] (night) on hud.json"
    /// Whether the solar disc must be open to the eye ("expect": {"sun_in_view": true}, or a
    /// name that says "sun in view"): the study refuses the condition otherwise.
    std::optional<bool> expectSunInView;
};

struct Study {
    std::string path, basePath, baseDir;
    std::string digest;  ///< of the study file's text (core/digest.h), for resuming a study
    double timeS = 20;   ///< per condition, both renders together
    hud::Observer observer;
    /// The observer's polarized sunglasses ("observer": {"sunglasses": true}) as JSON text,
    /// given to every condition's HUD as "hud.eye.sunglasses"; empty: none.
    std::string sunglassesJson;
    hud::Criteria criteria;
    int fisheyeSize = 96;
    double glareTimeFraction = 0.2;
    std::vector<StudyCondition> conditions;
};

/// Reads and validates; throws InputError naming the file and key (for a bad override: the
/// condition and the path).
Study loadStudy(const std::string& path);

/// Applies one override path (dotted keys and [index]) to a JSON text; exposed for tests.
std::string applyOverride(const std::string& jsonText, const std::string& path,
                          const std::string& valueJson);

}  // namespace imphoton::study

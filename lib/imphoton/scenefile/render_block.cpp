// "render": the method, the stopping rule and the photon methods' settings (the builder checks
// the values; only what does not fit the settings' types is checked here).
#include "imphoton/scenefile/blocks.h"

namespace imphoton::scenefile::detail {

namespace {

// render.guide_light_paths: true, false or "auto" (the default).
LightGuide parseGuide(Node& n) {
    const char* key = "guide_light_paths";
    if (!n.has(key)) return LightGuide::Auto;
    const json& v = n.get(key);
    if (v.is_boolean()) return *lightGuideOf(v.get<bool>() ? "true" : "false");
    if (v.is_string() && v.get<std::string>() == "auto") return LightGuide::Auto;
    std::string got = typeName(v);
    if (v.is_string()) got = std::string("'").append(v.get<std::string>()).append("'");
    n.failAt(n.keyPath(key), std::string("must be true, false or \"auto\", got ").append(got));
}

}  // namespace

RenderSettings parseRender(Node n) {
    RenderSettings r;
    r.method = n.string("method", r.method);
    r.timeS = n.number("time", 0);
    r.targetError = n.number("target_error", 0);
    const int seed = n.integer("seed", 1);
    if (seed < 0) n.failAt(n.keyPath("seed"), "must be >= 0");
    r.seed = static_cast<uint64_t>(seed);
    r.spp = n.integer("spp", 0);
    r.phases = n.integer("phases", 0);
    r.samplesPerPhase = n.integer("samples_per_phase", r.samplesPerPhase);
    r.maxDepth = n.integer("max_depth", r.maxDepth);
    const int lightPaths = n.integer("light_paths_per_phase", 0);
    if (lightPaths < 0) n.failAt(n.keyPath("light_paths_per_phase"), "must be >= 0");
    r.photon.lightPathsPerPhase = static_cast<uint64_t>(lightPaths);
    PhotonSettings& p = r.photon;
    p.radiusFactor = static_cast<float>(n.number("radius_factor", p.radiusFactor));
    p.imphotonRadiusFactor =
        static_cast<float>(n.number("imphoton_radius_factor", p.imphotonRadiusFactor));
    p.causticRadiusFactor =
        static_cast<float>(n.number("caustic_radius_factor", p.causticRadiusFactor));
    p.filterRadiusFactor =
        static_cast<float>(n.number("filter_radius_factor", p.filterRadiusFactor));
    p.alpha = static_cast<float>(n.number("alpha", p.alpha));
    p.mergeDepth = n.integer("merge_depth", p.mergeDepth);
    p.guideLightPaths = parseGuide(n);
    const std::string polar = n.string("polarization", "auto");
    if (polar != "auto" && polar != "on")
        n.failAt(n.keyPath("polarization"), "must be \"auto\" or \"on\", got '" + polar + "'");
    r.polarization = polar == "on";
    n.finish();
    return r;
}

}  // namespace imphoton::scenefile::detail

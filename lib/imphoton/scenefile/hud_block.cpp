#include "imphoton/scenefile/hud_block.h"

#include "imphoton/scenefile/blocks.h"

namespace imphoton::scenefile::detail {

namespace {

// [a, b] with both finite.
std::pair<double, double> pair2(Node& n, const std::string& key, std::pair<double, double> def) {
    if (!n.has(key)) return def;
    const json& v = n.get(key);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
        n.failAt(n.keyPath(key), "must be an array of 2 numbers");
    const double a = v[0].get<double>(), b = v[1].get<double>();
    if (!std::isfinite(a) || !std::isfinite(b)) n.failAt(n.keyPath(key), "must be finite");
    return {a, b};
}

void parseEye(Node e, hud::HudParams& p) {
    p.eyePosition = e.vec3("position", p.eyePosition);
    std::tie(p.eyeOffsetX, p.eyeOffsetZ) = pair2(e, "offset", {p.eyeOffsetX, p.eyeOffsetZ});
    std::tie(p.eyeboxWidth, p.eyeboxHeight) = pair2(e, "eyebox", {p.eyeboxWidth, p.eyeboxHeight});
    if (e.has("sunglasses")) {
        const json& v = e.get("sunglasses");
        if (v.is_boolean()) {
            p.sunglasses = v.get<bool>();
        } else if (v.is_array()) {
            // Just the axis: an ideal analyzer.
            p.sunglassesAxis = e.vec3("sunglasses");
            if (!(length(p.sunglassesAxis) > 0))
                e.failAt(e.keyPath("sunglasses"), "must not be a zero axis");
            p.sunglassesAxis = normalize(p.sunglassesAxis);
            p.sunglasses = true;
        } else if (v.is_object()) {
            // An analyzer in front of the eye (polarized sunglasses pass vertical E).
            Node g = e.child("sunglasses");
            const PolarizerKeys k = parsePolarizerKeys(g, &p.sunglassesAxis);
            p.sunglasses = true;
            p.sunglassesAxis = k.axis;
            p.sunglassesTransmittance = k.transmittance;
            p.sunglassesExtinction = k.extinctionRatio;
            g.finish();
        } else {
            e.failAt(e.keyPath("sunglasses"),
                     std::string("must be ") + hud::HudParams::kSunglassesForms);
        }
    }
    e.finish();
}

void parseView(Node v, hud::HudParams& p) {
    p.viewFovDeg = v.number("fov_deg", p.viewFovDeg);
    p.viewWidth = v.integer("width", p.viewWidth);
    p.viewHeight = v.integer("height", p.viewHeight);
    v.finish();
}

void parseVirtualImage(Node v, hud::HudParams& p) {
    p.virtualImageDistance = v.number("distance", p.virtualImageDistance);
    p.lookDownDeg = v.number("look_down_deg", p.lookDownDeg);
    std::tie(p.imageFovHDeg, p.imageFovVDeg) =
        pair2(v, "fov_deg", {p.imageFovHDeg, p.imageFovVDeg});
    v.finish();
}

void parseWindshield(Node w, hud::HudParams& p) {
    p.windshieldModel = w.string("model", p.windshieldModel);
    p.rakeDeg = w.number("rake_deg", p.rakeDeg);
    p.windshieldDistance = w.number("distance", p.windshieldDistance);
    p.windshieldThickness = w.number("thickness", p.windshieldThickness);
    p.windshieldIor = w.number("ior", p.windshieldIor);
    p.combinerReflectance = w.number("reflectance", p.combinerReflectance);
    p.combinerTransmittance = w.number("transmittance", p.combinerTransmittance);
    if (w.has("p_film_reflectance")) {
        if (p.windshieldModel == "coated")
            w.failAt(w.keyPath("p_film_reflectance"),
                     "needs a glass windshield (\"model\": \"slab\" or \"wedge\"), not "
                     "'coated'");
        p.pFilmReflectance = w.number("p_film_reflectance");
        if (!(p.pFilmReflectance >= 0 && p.pFilmReflectance < 1))
            w.failAt(w.keyPath("p_film_reflectance"), "must be in [0, 1)");
    }
    if (w.has("wedge_mrad")) {
        if (p.windshieldModel != "wedge")
            w.failAt(w.keyPath("wedge_mrad"),
                     "needs \"model\": \"wedge\" (the model is '" + p.windshieldModel + "')");
        const json& v = w.get("wedge_mrad");
        if (v.is_string() && v.get<std::string>() == "auto")
            p.wedgeAuto = true;
        else
            p.wedgeMrad = w.number("wedge_mrad");
    } else if (p.windshieldModel == "wedge") {
        p.wedgeAuto = true;  // a wedge without an angle: the one that removes the ghost
    }
    w.finish();
}

void parseOptics(Node o, hud::HudParams& p) {
    p.concaveDistance = o.number("concave_distance", p.concaveDistance);
    p.foldDistance = o.number("fold_distance", p.foldDistance);
    p.pguDistance = o.number("pgu_distance", p.pguDistance);
    p.foldBeamElevationDeg = o.number("fold_beam_elevation_deg", p.foldBeamElevationDeg);
    p.pguBeamElevationDeg = o.number("pgu_beam_elevation_deg", p.pguBeamElevationDeg);
    p.concaveReflectance = o.number("concave_reflectance", p.concaveReflectance);
    p.foldReflectance = o.number("fold_reflectance", p.foldReflectance);
    p.concaveShape = o.string("concave_shape", p.concaveShape);
    p.pguTiltDeg = o.number("pgu_tilt_deg", p.pguTiltDeg);
    o.finish();
}

void parsePgu(Node g, hud::HudParams& p,
              const std::function<std::string(const std::string&)>& resolve) {
    p.ledLuminance = g.number("led_luminance", p.ledLuminance);
    p.contrastRatio = g.number("contrast_ratio", p.contrastRatio);
    p.symbols = g.string("symbols", p.symbols);
    if (g.has("image")) {
        if (g.has("symbols")) g.fail("give 'symbols' or 'image', not both");
        p.imagePath = resolve(g.string("image"));
    }
    p.pguReflectance = g.number("reflectance", p.pguReflectance);
    if (g.has("polarization")) {
        const json& v = g.get("polarization");
        const std::string what = v.is_string() ? v.get<std::string>() : "";
        if (what == "s" || what == "p") {
            p.pguPolarizationDeg = what == "s" ? 0 : 90;
        } else if (what == "unpolarized") {
            p.pguPolarized = false;
        } else if (v.is_number()) {
            p.pguPolarizationDeg = v.get<double>();
            if (!std::isfinite(p.pguPolarizationDeg) || std::abs(p.pguPolarizationDeg) > 180)
                g.failAt(g.keyPath("polarization"), "must be in [-180, 180] degrees from s");
        } else {
            g.failAt(g.keyPath("polarization"),
                     "must be \"s\", \"p\", \"unpolarized\" or an angle in degrees from s");
        }
    }
    g.finish();
}

void parseCar(Node c, hud::HudParams& p) {
    p.dashboardHeight = c.number("dashboard_height", p.dashboardHeight);
    p.cabinWidth = c.number("cabin_width", p.cabinWidth);
    p.roofHeight = c.number("roof_height", p.roofHeight);
    p.hoodLength = c.number("hood_length", p.hoodLength);
    p.driverOffset = c.number("driver_offset", p.driverOffset);
    p.dashboardReflectance = c.number("dashboard_reflectance", p.dashboardReflectance);
    p.headlinerReflectance = c.number("headliner_reflectance", p.headlinerReflectance);
    p.bodyReflectance = c.number("body_reflectance", p.bodyReflectance);
    c.finish();
}

}  // namespace

hud::HudParams parseHudBlock(Node n,
                             const std::function<std::string(const std::string&)>& resolve) {
    hud::HudParams p;
    if (n.has("eye")) parseEye(n.child("eye"), p);
    if (n.has("view")) parseView(n.child("view"), p);
    if (n.has("virtual_image")) parseVirtualImage(n.child("virtual_image"), p);
    if (n.has("windshield")) parseWindshield(n.child("windshield"), p);
    if (n.has("optics")) parseOptics(n.child("optics"), p);
    if (n.has("pgu")) parsePgu(n.child("pgu"), p, resolve);
    if (n.has("car")) parseCar(n.child("car"), p);
    // A flat projection mirror puts the image where the layout does; an explicit distance must
    // agree with it (checked by the design).
    if (p.concaveShape == "flat" &&
        !(n.has("virtual_image") && n.get("virtual_image").contains("distance")))
        p.virtualImageDistance = 0;
    n.finish();
    return p;
}

}  // namespace imphoton::scenefile::detail

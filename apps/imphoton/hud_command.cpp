// imphoton hud SCENE.json: the head-up display a scene's "hud" block designs — mirror
// positions and sizes, the concave mirror's radius, the magnification, the LCD, the windshield
// incidence and the optics' luminance factor — after checking the built optics (the beam from
// the whole eyebox reaches the LCD, no mirror cuts another), and its optical figures over the
// eyebox (hud/eyebox_optics.h): image distance, look-down, field of view, distortion, ghost,
// binocular disparity. Optionally writes the LCD picture and the distortion plot.
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <tuple>

#include "commands.h"
#include "hud_plot.h"
#include "imphoton/core/error.h"
#include "imphoton/hud/eyebox_optics.h"
#include "imphoton/hud/hud_polarization.h"
#include "imphoton/hud/hud_regions.h"
#include "imphoton/io/png.h"

namespace imphoton::cli {

namespace {

struct HudOptions {
    std::string scene, json, picture, plot;
    std::string eyeboxGrid = "3x3", imageGrid = "9x5";
    double ipd = 0.065;
};

nlohmann::json vec(Vec3d v) {
    return {v.x, v.y, v.z};
}
nlohmann::json rect(const hud::Rect& r) {
    return {{"centre", vec(r.centre)},
            {"normal", vec(r.normal())},
            {"size", {2 * r.halfU, 2 * r.halfV}}};
}

// "NxM" -> (N, M); the flag named in the error.
std::pair<int, int> parseGrid(const std::string& flag, const std::string& text) {
    const auto x = text.find_first_of("xX");
    try {
        if (x != std::string::npos) {
            size_t a = 0, b = 0;
            const int n = std::stoi(text.substr(0, x), &a);
            const int m = std::stoi(text.substr(x + 1), &b);
            if (a == x && b == text.size() - x - 1) return {n, m};
        }
    } catch (const std::exception&) {
    }
    throw InputError(flag + " " + text + ": must be COLUMNSxROWS, e.g. 3x3");
}

nlohmann::json opt(const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json imagePointJson(const hud::ImagePointOptics& q) {
    nlohmann::json j = {
        {"column", q.column}, {"row", q.row}, {"lcd_m", {q.lcd.u, q.lcd.v}}, {"traced", q.traced}};
    if (!q.traced) return j;
    j.update({{"vignetted", q.vignetted},
              {"azimuth_deg", q.azimuthDeg},
              {"elevation_deg", q.elevationDeg},
              {"vergence_h_dpt", q.vergenceHDpt},
              {"vergence_v_dpt", q.vergenceVDpt},
              {"luminance_factor", q.luminanceFactor},
              {"distortion_mrad", q.distortionMrad},
              {"ghost_separation_arcmin", opt(q.ghostSeparationArcmin)},
              {"ghost_ratio", opt(q.ghostRatio)},
              {"disparity_mrad", opt(q.disparityMrad)},
              {"dipvergence_mrad", opt(q.dipvergenceMrad)}});
    return j;
}

nlohmann::json eyePointJson(const hud::EyePointOptics& e) {
    nlohmann::json points = nlohmann::json::array();
    for (const hud::ImagePointOptics& q : e.points) points.push_back(imagePointJson(q));
    return {{"name", e.name},
            {"position_m", vec(e.position)},
            {"virtual_image_distance_m", opt(e.vidM)},
            {"virtual_image_distance_h_m", opt(e.vidHM)},
            {"virtual_image_distance_v_m", opt(e.vidVM)},
            {"vergence_h_dpt", e.vergenceHDpt},
            {"vergence_v_dpt", e.vergenceVDpt},
            {"astigmatism_dpt", e.astigmatismDpt},
            {"look_down_deg", e.lookDownDeg},
            {"look_over_deg", e.lookOverDeg},
            {"image_lowest_look_down_deg", e.lowestLookDownDeg},
            {"image_above_hood", e.imageAboveHood},
            {"fov_h_deg", e.fovHDeg},
            {"fov_v_deg", e.fovVDeg},
            {"distortion_max_mrad", e.distortionMaxMrad},
            {"distortion_rms_mrad", e.distortionRmsMrad},
            {"smile_mrad", e.smileMrad},
            {"keystone_percent", e.keystonePercent},
            {"rotation_mrad", e.rotationMrad},
            {"anamorphic_percent", e.anamorphicPercent},
            {"luminance_factor_centre", e.luminanceFactorCentre},
            {"luminance_factor_min", e.luminanceFactorMin},
            {"luminance_factor_max", e.luminanceFactorMax},
            {"luminance_uniformity", e.luminanceUniformity},
            {"ghost_separation_arcmin", opt(e.ghostSeparationCentreArcmin)},
            {"ghost_separation_max_arcmin", opt(e.ghostSeparationMaxArcmin)},
            {"ghost_ratio", opt(e.ghostRatioCentre)},
            {"ghost_ratio_s", opt(e.ghostRatioCentreS)},
            {"ghost_ratio_p", opt(e.ghostRatioCentreP)},
            {"binocular",
             {{"head_centre_m", vec(e.headCentre)},
              {"convergence_mrad", opt(e.convergenceCentreMrad)},
              {"disparity_min_mrad", opt(e.disparityMinMrad)},
              {"disparity_max_mrad", opt(e.disparityMaxMrad)},
              {"dipvergence_max_mrad", opt(e.dipvergenceMaxMrad)}}},
            {"traced_points", e.tracedPoints},
            {"vignetted_points", e.vignettedPoints},
            {"image_points", points}};
}

nlohmann::json eyeboxJson(const hud::EyeboxOptics& r) {
    nlohmann::json eyes = nlohmann::json::array();
    for (const hud::EyePointOptics& e : r.eyes) eyes.push_back(eyePointJson(e));
    return eyes;
}

nlohmann::json acrossJson(const hud::EyeboxOptics& r) {
    return {{"virtual_image_distance_min_m", r.vidMinM},
            {"virtual_image_distance_max_m", r.vidMaxM},
            {"look_down_min_deg", r.lookDownMinDeg},
            {"look_down_max_deg", r.lookDownMaxDeg},
            {"image_motion_max_mrad_per_10mm", r.imageMotionMaxMradPer10mm},
            {"dynamic_distortion_max_mrad_per_10mm", r.dynamicDistortionMaxMradPer10mm},
            {"disparity_min_mrad", opt(r.disparityMinMrad)},
            {"disparity_max_mrad", opt(r.disparityMaxMrad)},
            {"dipvergence_max_mrad", opt(r.dipvergenceMaxMrad)},
            {"binocular_limits_mrad",
             {{"divergence", r.limits.divergenceMrad},
              {"convergence", r.limits.convergenceMrad},
              {"dipvergence", r.limits.dipvergenceMrad}}},
            {"binocular_within_limits", r.binocularWithinLimits}};
}

int run(const HudOptions& o) {
    hud::EyeboxSettings settings;
    std::tie(settings.eyeboxColumns, settings.eyeboxRows) =
        parseGrid("--eyebox-grid", o.eyeboxGrid);
    std::tie(settings.imageColumns, settings.imageRows) = parseGrid("--image-grid", o.imageGrid);
    settings.ipd = o.ipd;
    scenefile::SceneFile sf = scenefile::loadSceneFile(o.scene, meshLoader());
    if (!sf.hud) throw InputError(o.scene + ": no 'hud' block");
    hud::checkEyeboxSettings(settings, sf.hud->params);
    auto scene = Scene::build(sf.scene);
    // The description is printed also when the check fails: it shows where the parts are.
    std::string problem;
    try {
        hud::verifyHud(*scene, *sf.hud, o.scene);
    } catch (const InputError& e) {
        problem = e.what();
    }
    const hud::HudParams& p = sf.hud->params;
    const hud::HudOptics& op = sf.hud->optics;
    const double cosI = std::cos(op.incidenceDeg * std::numbers::pi / 180.0);
    const hud::EyeboxOptics eyebox = hud::analyseEyebox(p, op, settings);
    // The chosen polarization state's factor (the renderer's unpolarized one without any).
    const double sunglasses = hud::sunglassesAngle(p, op.viewDir * -1.0, op.windshieldNormal);
    const hud::StateFactor state = hud::stateChainFactor(p, cosI, sunglasses);
    const double factor = hud::renderedChainFactor(p, cosI, sunglasses);
    nlohmann::json polar = {
        {"lcd", !p.pguPolarized                ? "unpolarized"
                : p.pguPolarizationDeg == 0.0  ? "s"
                : p.pguPolarizationDeg == 90.0 ? "p"
                                               : "angle"},
        {"p_film_reflectance", p.pFilmReflectance},
        {"sunglasses", p.sunglasses},
        {"ghost_ratio_centre", state.primary > 0 ? state.ghost / state.primary : 0.0}};
    if (p.pguPolarized) {
        polar["lcd_e_field_from_s_deg"] = p.pguPolarizationDeg;
        polar["lcd_axis"] = vec(hud::pguPolarizationAxis(op, p));
    }
    if (p.sunglasses) {
        polar["sunglasses_axis"] = vec(p.sunglassesAxis);
        polar["sunglasses_axis_from_s_deg"] = sunglasses * 180 / std::numbers::pi;
    }
    nlohmann::json j = {
        {"scene", o.scene},
        {"eye", vec(op.eye)},
        {"virtual_image",
         {{"distance_m", op.virtualImageDistance},
          {"fov_deg", {p.imageFovHDeg, p.imageFovVDeg}},
          {"look_down_deg", p.lookDownDeg}}},
        {"windshield",
         {{"model", p.windshieldModel},
          {"point", vec(op.windshieldPoint)},
          {"incidence_deg", op.incidenceDeg},
          {"thickness_m", p.windshieldThickness},
          {"wedge_mrad", op.wedgeMrad},
          {"wedge_auto", p.wedgeAuto},
          {"reflectance_inner_surface", hud::surfaceReflectance(p, cosI)}}},
        {"concave_mirror",
         {{"aperture", rect(op.concave)},
          {"shape", p.concaveShape},
          {"incidence_deg", op.concaveIncidenceDeg},
          {"radius_of_curvature_m", op.radiusOfCurvature},
          {"focal_length_m", op.focalLength},
          {"reflectance", p.concaveReflectance}}},
        {"fold_mirror", {{"aperture", rect(op.fold)}, {"reflectance", p.foldReflectance}}},
        {"lcd",
         {{"rect", rect(op.pgu)},
          {"led_luminance_cd_m2", p.ledLuminance},
          {"black_level", 1.0 / p.contrastRatio},
          {"picture", sf.hud->pictureSource},
          {"mirrored_texture", op.pguMirrored},
          {"tilt_deg", op.pguTiltDeg}}},
        {"object_distance_m", op.objectDistance},
        {"image_distance_behind_mirror_m", op.imageDistance},
        {"magnification", op.magnification},
        {"dashboard_opening", rect(op.dashOpening)},
        {"polarization", polar},
        {"optics_factor_centre", factor},
        {"optics_factor_centre_unpolarized", hud::unpolarizedChainFactor(p, cosI)},
        {"optics_factor_centre_s", hud::linearStateChainFactor(p, cosI, 0)},
        {"optics_factor_centre_p", hud::linearStateChainFactor(p, cosI, 90)},
        {"symbol_luminance_centre_cd_m2", p.ledLuminance * factor},
        {"spot_luminance_centre_cd_m2", p.ledLuminance / p.contrastRatio * factor},
        {"verified", problem.empty()},
        {"eyebox_grid", {settings.eyeboxColumns, settings.eyeboxRows}},
        {"image_grid", {settings.imageColumns, settings.imageRows}},
        {"ipd_m", settings.ipd},
        {"eyebox", eyeboxJson(eyebox)},
        {"across_eyebox", acrossJson(eyebox)}};
    if (!problem.empty()) j["problem"] = problem;
    emitJson(j.dump(2) + "\n", o.json);
    if (!problem.empty()) throw InputError(problem);
    if (!o.picture.empty()) {
        io::writeImagePng(o.picture, *sf.hud->picture);
    }
    if (!o.plot.empty()) writeEyeboxPlot(o.plot, eyebox);
    return 0;
}

}  // namespace

Runner addHudCommand(CLI::App& app) {
    auto o = std::make_shared<HudOptions>();
    CLI::App* c = app.add_subcommand(
        "hud",
        "Describe and check the head-up display of a scene's \"hud\" block: mirror positions and\n"
        "sizes, concave mirror radius, magnification, LCD size, windshield incidence and the\n"
        "optics' luminance factor (symbol luminance = LED luminance x factor) for the HUD's\n"
        "polarization (the LCD's state at the windshield, a p film, sunglasses), with the ghost\n"
        "ratio for it, and for s and p light and unpolarized. Exit status 1 if\n"
        "the parameters are impossible or the built optics do not pass the beam.\n"
        "Then the optical figures over the eyebox, traced through the specular chain without\n"
        "noise: for each eye point (\"eyebox\", 3 x 3 by default, named as SAE J1757-2 names its\n"
        "measuring points: CE5 the centre) virtual image distance horizontally and vertically and\n"
        "the astigmatism, look-down and look-over angles, field of view, static distortion,\n"
        "luminance factor and uniformity, ghost separation and ratio, binocular disparity; and\n"
        "\"across_eyebox\": image motion and dynamic distortion per 10 mm of eye movement, the\n"
        "spread of distance and look-down. Every key names its unit (_m, _deg, _mrad, _arcmin,\n"
        "_dpt, _percent).");
    c->add_option("scene", o->scene, "Scene file with a \"hud\" block")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--json", o->json, "Also write the JSON to this file");
    c->add_option("--picture", o->picture, "Write the LCD picture (PNG) here");
    c->add_option("--eyebox-grid", o->eyeboxGrid,
                  "Eye points over the eyebox, COLUMNSxROWS, each 1 .. 25 (default 3x3)");
    c->add_option("--image-grid", o->imageGrid,
                  "LCD points traced from each eye point, COLUMNSxROWS, each 2 .. 65 (default "
                  "9x5)");
    c->add_option("--ipd", o->ipd,
                  "Interpupillary distance for the binocular disparity, m (default 0.065); at "
                  "most the eyebox's width");
    c->add_option("--plot", o->plot,
                  "Draw the distorted image grid over the ideal one and the ghost offsets, per "
                  "eye point, magnified (SVG, or PNG by the extension)");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli

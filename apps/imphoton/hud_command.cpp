// imphoton hud SCENE.json: the head-up display a scene's "hud" block designs — mirror
// positions and sizes, the concave mirror's radius, the magnification, the LCD, the windshield
// incidence and the optics' luminance factor — after checking the built optics (the beam from
// the whole eyebox reaches the LCD, no mirror cuts another). Optionally writes the LCD picture.
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "commands.h"
#include "imphoton/core/error.h"
#include "imphoton/hud/hud_regions.h"
#include "imphoton/io/png.h"

namespace imphoton::cli {

namespace {

struct HudOptions {
    std::string scene, json, picture;
};

nlohmann::json vec(Vec3d v) {
    return {v.x, v.y, v.z};
}
nlohmann::json rect(const hud::Rect& r) {
    return {{"centre", vec(r.centre)},
            {"normal", vec(r.normal())},
            {"size", {2 * r.halfU, 2 * r.halfV}}};
}

int run(const HudOptions& o) {
    scenefile::SceneFile sf = scenefile::loadSceneFile(o.scene, meshLoader());
    if (!sf.hud) throw InputError(o.scene + ": no 'hud' block");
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
    nlohmann::json j = {
        {"scene", o.scene},
        {"eye", vec(op.eye)},
        {"virtual_image",
         {{"distance_m", p.virtualImageDistance},
          {"fov_deg", {p.imageFovHDeg, p.imageFovVDeg}},
          {"look_down_deg", p.lookDownDeg}}},
        {"windshield",
         {{"model", p.windshieldModel},
          {"point", vec(op.windshieldPoint)},
          {"incidence_deg", op.incidenceDeg},
          {"reflectance_inner_surface", hud::surfaceReflectance(p, cosI)}}},
        {"concave_mirror",
         {{"aperture", rect(op.concave)},
          {"radius_of_curvature_m", op.radiusOfCurvature},
          {"focal_length_m", op.focalLength},
          {"reflectance", p.concaveReflectance}}},
        {"fold_mirror", {{"aperture", rect(op.fold)}, {"reflectance", p.foldReflectance}}},
        {"lcd",
         {{"rect", rect(op.pgu)},
          {"led_luminance_cd_m2", p.ledLuminance},
          {"black_level", 1.0 / p.contrastRatio},
          {"picture", sf.hud->pictureSource},
          {"mirrored_texture", op.pguMirrored}}},
        {"object_distance_m", op.objectDistance},
        {"image_distance_behind_mirror_m", op.imageDistance},
        {"magnification", op.magnification},
        {"dashboard_opening", rect(op.dashOpening)},
        {"optics_factor_centre", hud::chainFactor(p, cosI)},
        {"symbol_luminance_centre_cd_m2", p.ledLuminance * hud::chainFactor(p, cosI)},
        {"spot_luminance_centre_cd_m2",
         p.ledLuminance / p.contrastRatio * hud::chainFactor(p, cosI)},
        {"verified", problem.empty()}};
    if (!problem.empty()) j["problem"] = problem;
    emitJson(j.dump(2) + "\n", o.json);
    if (!problem.empty()) throw InputError(problem);
    if (!o.picture.empty()) {
        io::writeImagePng(o.picture, *sf.hud->picture);
    }
    return 0;
}

}  // namespace

Runner addHudCommand(CLI::App& app) {
    auto o = std::make_shared<HudOptions>();
    CLI::App* c = app.add_subcommand(
        "hud",
        "Describe and check the head-up display of a scene's \"hud\" block: mirror positions and\n"
        "sizes, concave mirror radius, magnification, LCD size, windshield incidence and the\n"
        "optics' luminance factor (symbol luminance = LED luminance x factor). Exit status 1 if\n"
        "the parameters are impossible or the built optics do not pass the beam.");
    c->add_option("scene", o->scene, "Scene file with a \"hud\" block")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--json", o->json, "Also write the JSON to this file");
    c->add_option("--picture", o->picture, "Write the LCD picture (PNG) here");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli

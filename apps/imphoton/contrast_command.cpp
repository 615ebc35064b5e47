// imphoton contrast IN.exr --target MASK.png --background MASK.png: contrast and visibility
// of a target (a HUD symbol, the LCD's bright spot) against its background, as JSON.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>

#include "commands.h"
#include "imphoton/analysis/contrast.h"
#include "imphoton/analysis/segmentation.h"
#include "imphoton/core/error.h"
#include "imphoton/io/analysis_input.h"
#include "imphoton/io/exr.h"
#include "imphoton/io/png.h"
#include "imphoton/io/radiance_hdr.h"

namespace imphoton::cli {

namespace {

struct ContrastCliOptions {
    std::string input, target, background, json, projection, region;
    bool autoSegment = false;
    double fovDeg = -1, age = 23, exposure = 2, k = 1, veiling = 0, requiredVl = 1;
};

int run(const ContrastCliOptions& o) {
    const io::ExrLuminance e = io::readLuminanceImage(o.input);
    io::Mask t, b;
    if (o.autoSegment) {
        // Otsu on log luminance (within --region if given), the background a ring around it.
        std::vector<uint8_t> region;
        if (!o.region.empty()) {
            const io::Mask r = io::readMask(o.region);
            if (r.width != e.width || r.height != e.height)
                throw InputError(o.region + ": mask is " + std::to_string(r.width) + " x " +
                                 std::to_string(r.height) + " pixels, the image " +
                                 std::to_string(e.width) + " x " + std::to_string(e.height));
            region = r.inside;
        }
        analysis::LuminanceImage img{e.width, e.height, e.Y};
        analysis::Segmentation seg;
        try {
            seg = analysis::segmentTarget(img, 3, region.empty() ? nullptr : &region);
        } catch (const InputError& err) {
            throw InputError(o.input + ": " + err.what());
        }
        t = {e.width, e.height, seg.target};
        b = {e.width, e.height, seg.background};
    } else {
        if (o.target.empty() || o.background.empty())
            throw InputError("contrast: give --target and --background masks, or --auto");
        t = io::readMask(o.target);
        b = io::readMask(o.background);
    }
    for (const auto* m : {&t, &b})
        if (m->width != e.width || m->height != e.height)
            throw InputError((m == &t ? o.target : o.background) + ": mask is " +
                             std::to_string(m->width) + " x " + std::to_string(m->height) +
                             " pixels, the image " + std::to_string(e.width) + " x " +
                             std::to_string(e.height));
    analysis::ContrastInput in =
        io::contrastInput(e, t, b, io::centralPixelAngle(e, o.input, o.projection, o.fovDeg));
    in.veilingCdM2 = o.veiling;
    in.ageYears = o.age;
    in.exposureS = o.exposure;
    in.k = o.k;
    in.requiredVl = o.requiredVl;
    analysis::ContrastResult r;
    try {
        r = analysis::analyseContrast(in);
    } catch (const InputError& err) {
        throw InputError(o.input + ": " + err.what());
    }
    std::ostringstream j;
    j << "{\n  \"image\": \"" << o.input
      << "\",\n  \"target_luminance_cd_m2\": " << jsonNumber(r.targetCdM2)
      << ",\n  \"background_luminance_cd_m2\": " << jsonNumber(r.backgroundCdM2)
      << ",\n  \"veiling_luminance_cd_m2\": " << jsonNumber(o.veiling)
      << ",\n  \"weber_contrast\": " << jsonNumber(r.weber)
      << ",\n  \"michelson_contrast\": " << jsonNumber(r.michelson)
      << ",\n  \"contrast_ratio\": " << jsonNumber(r.ratio)
      << ",\n  \"target_size_arcmin\": " << jsonNumber(r.targetArcmin)
      << ",\n  \"threshold_delta_l_cd_m2\": " << jsonNumber(r.thresholdDeltaLCdM2)
      << ",\n  \"visibility_level\": " << jsonNumber(r.visibilityLevel)
      << ",\n  \"required_visibility_level\": " << jsonNumber(o.requiredVl)
      << ",\n  \"visible\": " << (r.visible ? "true" : "false")
      << ",\n  \"model\": \"Adrian 1989, k " << jsonNumber(o.k) << ", age " << jsonNumber(o.age)
      << ", exposure " << jsonNumber(o.exposure) << " s\"\n}\n";
    emitJson(j.str(), o.json);
    return 0;
}

}  // namespace

Runner addContrastCommand(CLI::App& app) {
    auto o = std::make_shared<ContrastCliOptions>();
    CLI::App* c = app.add_subcommand(
        "contrast",
        "Contrast and visibility of a target against its background in a luminance EXR, from two\n"
        "masks (non-black pixels are in the region): luminances, Weber and Michelson contrast,\n"
        "contrast ratio, the target's angular size, Adrian's threshold luminance difference and "
        "the\n"
        "visibility level VL = |Lt - Lb| / dL_th, with an optional veiling luminance added to "
        "both.");
    c->add_option("image", o->input, "Luminance EXR or Radiance picture (.hdr, .pic)")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--target", o->target, "Target mask (PNG, same size)");
    c->add_option("--background", o->background, "Background mask (PNG, same size)");
    c->add_flag("--auto", o->autoSegment,
                "Find the target automatically (Otsu threshold on log luminance, morphological "
                "opening) and "
                "take a 3-pixel ring around it as the background");
    c->add_option("--region", o->region, "With --auto: search only inside this mask");
    c->add_option("--projection", o->projection,
                  "perspective, equidistant or equisolid (default: EXR header or VIEW line)");
    c->add_option("--fov-deg", o->fovDeg,
                  "Field of view in degrees (default: EXR header or VIEW line)");
    c->add_option("--age", o->age, "Observer age in years (default 23)");
    c->add_option("--exposure-s", o->exposure, "Observation time in seconds (default 2)");
    c->add_option("--k", o->k,
                  "Detection factor: 1 = 50 % in the laboratory (default), RP-8 uses 2.6");
    c->add_option("--veiling", o->veiling,
                  "Veiling luminance in cd/m² added to target and background (default 0)");
    c->add_option("--required-vl", o->requiredVl,
                  "Visibility level counted as visible (default 1)");
    c->add_option("--json", o->json, "Also write the JSON to this file");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli

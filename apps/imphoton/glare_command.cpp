// imphoton glare IN.exr: discomfort and disability glare of a fisheye luminance image, as JSON.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "commands.h"
#include "imphoton/analysis/glare.h"
#include "imphoton/core/error.h"
#include "imphoton/io/exr.h"
#include "imphoton/io/radiance_hdr.h"

namespace imphoton::cli {

namespace {

struct GlareCliOptions {
    std::string input, json, projection;
    double fovDeg = -1, threshold = -1, thresholdFactor = -1, age = 25, pigmentation = 1;
    std::vector<double> taskZone;
};

int run(const GlareCliOptions& o) {
    const io::ExrLuminance e = io::readLuminanceImage(o.input);
    analysis::GlareOptions opt;
    // Projection and field of view: the flags, else the header the renderer writes.
    std::string proj = o.projection;
    if (proj.empty()) {
        const auto it = e.attrs.strings.find("imphoton:projection");
        proj = it != e.attrs.strings.end() ? it->second : "";
        if (proj.empty())
            throw InputError(
                o.input +
                ": the header does not say how the image was projected; pass --projection");
        if (proj == "perspective")
            throw InputError(o.input +
                             ": glare analysis needs a fisheye image, the header says perspective "
                             "(pass --projection to override)");
    }
    if (proj == "equidistant")
        opt.projection = analysis::Projection::Equidistant;
    else if (proj == "equisolid")
        opt.projection = analysis::Projection::Equisolid;
    else
        throw InputError(o.input + ": unknown projection '" + proj +
                         "' (expected equidistant or equisolid)");
    opt.fovDeg = o.fovDeg;
    if (opt.fovDeg <= 0) {
        const auto it = e.attrs.numbers.find("imphoton:fov_deg");
        opt.fovDeg = it != e.attrs.numbers.end() ? it->second : 180.0;
    }
    if (o.threshold > 0) opt.thresholdCdM2 = o.threshold;
    if (o.thresholdFactor > 0) opt.thresholdFactor = o.thresholdFactor;
    opt.ageYears = o.age;
    opt.pigmentation = o.pigmentation;
    if (!o.taskZone.empty()) {
        opt.hasTaskZone = true;
        opt.taskX = o.taskZone[0], opt.taskY = o.taskZone[1], opt.taskRadiusPx = o.taskZone[2];
    }
    analysis::LuminanceImage img{e.width, e.height, e.Y};
    analysis::GlareResult r;
    try {
        r = analysis::analyseGlare(img, opt);
    } catch (const InputError& err) {
        throw InputError(o.input + ": " + err.what());
    }
    std::ostringstream j;
    j << "{\n  \"image\": \"" << o.input << "\",\n  \"projection\": \"" << proj
      << "\",\n  \"fov_deg\": " << jsonNumber(opt.fovDeg)
      << ",\n  \"threshold_cd_m2\": " << jsonNumber(r.thresholdCdM2)
      << ",\n  \"task_luminance_cd_m2\": " << jsonNumber(r.taskLuminanceCdM2)
      << ",\n  \"ev_lx\": " << jsonNumber(r.evLx)
      << ",\n  \"direct_ev_lx\": " << jsonNumber(r.directEvLx)
      << ",\n  \"background_luminance_cd_m2\": " << jsonNumber(r.backgroundCdM2)
      << ",\n  \"dgp\": " << jsonNumber(r.dgp) << ",\n  \"ugr\": " << jsonNumber(r.ugr)
      << ",\n  \"dgi\": " << jsonNumber(r.dgi)
      << ",\n  \"veiling_luminance_cd_m2\": " << jsonNumber(r.veilingLuminanceCdM2)
      << ",\n  \"age_years\": " << jsonNumber(opt.ageYears) << ",\n  \"sources\": [";
    for (size_t i = 0; i < r.sources.size(); ++i) {
        const auto& s = r.sources[i];
        j << (i ? ",\n" : "\n") << "    {\"luminance_cd_m2\": " << jsonNumber(s.luminanceCdM2)
          << ", \"solid_angle_sr\": " << jsonNumber(s.solidAngleSr)
          << ", \"position_index\": " << jsonNumber(s.positionIndex) << ", \"direction\": ["
          << jsonNumber(s.direction.x) << ", " << jsonNumber(s.direction.y) << ", "
          << jsonNumber(s.direction.z) << "], \"pixels\": " << s.pixels << "}";
    }
    j << (r.sources.empty() ? "]\n}\n" : "\n  ]\n}\n");
    emitJson(j.str(), o.json);
    return 0;
}

}  // namespace

Runner addGlareCommand(CLI::App& app) {
    auto o = std::make_shared<GlareCliOptions>();
    CLI::App* c = app.add_subcommand(
        "glare",
        "Glare of a fisheye luminance image (EXR with Y in cd/m², or a Radiance .hdr/.pic picture\n"
        "whose VIEW line says -vta; the view direction is the image\n"
        "centre, image up is up): vertical eye illuminance Ev, DGP (Wienold & Christoffersen "
        "2006),\n"
        "UGR (CIE 117), DGI (Hopkinson), CIE disability-glare veiling luminance, and the glare\n"
        "sources (pixels above the threshold, merged by 8-connectivity). Prints JSON.");
    c->add_option("image", o->input,
                  "Luminance EXR or Radiance picture (from 'imphoton render' with a fisheye "
                  "camera, or any other)")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--projection", o->projection,
                  "equidistant or equisolid (default: from the EXR header or the picture's VIEW)");
    c->add_option("--fov-deg", o->fovDeg,
                  "Field of view in degrees (default: from the header, else 180)");
    c->add_option("--threshold", o->threshold, "Glare-source threshold in cd/m² (default 2000)");
    c->add_option("--threshold-factor", o->thresholdFactor,
                  "Threshold as a factor times the mean image luminance (instead of --threshold)");
    c->add_option("--task-zone", o->taskZone,
                  "Task zone X Y R in pixels: the threshold becomes --threshold-factor (default 5) "
                  "times its mean "
                  "luminance")
        ->expected(3);
    c->add_option("--age", o->age, "Observer age in years, for the veiling luminance (default 25)");
    c->add_option("--pigmentation", o->pigmentation,
                  "Eye pigmentation factor p (0 very dark ... 1.2 very light blue; default 1)");
    c->add_option("--json", o->json, "Also write the JSON to this file");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli

// imphoton study STUDY.json -o OUT: renders each condition of a HUD study (the driver's view,
// and a fisheye from the eye for glare), measures symbol and spot against their backgrounds,
// and writes per condition an EXR, a false-colour PNG and a log, plus summary.json and
// report.html — rewritten after every condition, so an interrupted study keeps what it did.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "imphoton/analysis/false_color.h"
#include "imphoton/analysis/glare.h"
#include "imphoton/core/error.h"
#include "imphoton/hud/hud_regions.h"
#include "imphoton/io/convergence_log.h"
#include "imphoton/io/exr.h"
#include "imphoton/io/text_file.h"
#include "imphoton/study/study_report.h"
#include "interrupt.h"
#include "progress.h"

namespace imphoton::cli {

namespace {

namespace fs = std::filesystem;

struct StudyOptions {
    std::string study, output, method;
    double timeS = -1;
    int threads = 0;
    int64_t seed = -1;
    bool quiet = false;
};

std::string slug(const std::string& s) {
    std::string o;
    for (unsigned char c : s) {
        if (std::isalnum(c))
            o += static_cast<char>(std::tolower(c));
        else if (!o.empty() && o.back() != '-')
            o += '-';
    }
    while (!o.empty() && o.back() == '-') o.pop_back();
    return o.empty() ? "condition" : o.substr(0, 48);
}

analysis::LuminanceImage luminance(const Film& f) {
    analysis::LuminanceImage img;
    img.width = f.width();
    img.height = f.height();
    img.Y.resize(static_cast<size_t>(img.width) * img.height);
    for (size_t i = 0; i < img.Y.size(); ++i)
        img.Y[i] = static_cast<float>(std::max(0.0, f.meanY(i)));
    return img;
}

int run(const StudyOptions& o) {
    const study::Study st = study::loadStudy(o.study);
    const fs::path out(o.output);
    fs::create_directories(out);
    const double timeS = o.timeS > 0 ? o.timeS : st.timeS;
    std::vector<study::StudyResult> results;
    InterruptFlags flags;
    InterruptGuard guard(&flags);

    for (size_t ci = 0; ci < st.conditions.size() && !flags.stop; ++ci) {
        const study::StudyCondition& c = st.conditions[ci];
        scenefile::SceneFile sf =
            scenefile::parseScene(c.sceneText, c.label, st.baseDir, meshLoader());
        if (!sf.hud) throw InputError(c.label + ": the scene has no 'hud' block");
        auto scene = Scene::build(sf.scene);
        hud::verifyHud(*scene, *sf.hud, c.label);
        const hud::HudRegions regions = hud::traceRegions(*scene, *sf.hud);
        if (!o.quiet)
            std::fprintf(stderr, "imphoton: study: [%zu/%zu] %s%s%s\n", ci + 1,
                         st.conditions.size(), c.name.c_str(),
                         sf.environmentSummary.empty() ? "" : " — ", sf.environmentSummary.c_str());

        RenderSettings s = sf.render;
        s.targetError = 0;
        s.spp = 0;
        s.phases = 0;
        if (!o.method.empty()) s.method = o.method;
        if (o.seed >= 0) s.seed = static_cast<uint64_t>(o.seed);
        if (o.threads > 0) s.threads = o.threads;
        s.timeS = timeS * (1 - st.glareTimeFraction);
        Progress progress(!o.quiet);
        RenderResult r = render(
            *scene, s, &flags,
            [&](const RenderResult& rr, const RenderSettings& ss) { progress.update(rr, ss); });
        progress.finish();
        if (r.phases.empty()) break;

        // Glare from the eye: a fisheye along the look-down ray.
        SceneDescription fish = sf.scene;
        fish.camera.type = CameraType::Fisheye;
        fish.camera.projection = FisheyeProjection::Equidistant;
        fish.camera.fovDeg = 180;
        fish.camera.width = fish.camera.height = st.fisheyeSize;
        auto fishScene = Scene::build(fish);
        RenderSettings fishSettings = s;
        fishSettings.timeS = timeS * st.glareTimeFraction;
        RenderResult fr = render(*fishScene, fishSettings, &flags);
        if (fr.phases.empty()) break;
        analysis::GlareOptions go;
        go.projection = analysis::Projection::Equidistant;
        go.fovDeg = 180;
        go.ageYears = st.observer.ageYears;
        const analysis::GlareResult glare = analysis::analyseGlare(luminance(fr.film), go);

        const std::string stem =
            (ci + 1 < 10 ? "0" : "") + std::to_string(ci + 1) + "-" + slug(c.name);
        study::StudyResult res;
        res.name = c.name;
        res.image = stem + ".exr";
        res.falseColor = stem + ".png";
        res.fisheyeImage = stem + "-fisheye.exr";
        res.method = r.method;
        res.environment = sf.environmentSummary.empty() ? "none" : sf.environmentSummary;
        res.ledLuminance = sf.hud->params.ledLuminance;
        res.blackLevel = 1.0 / sf.hud->params.contrastRatio;
        res.timeS = r.totalTimeS + fr.totalTimeS;
        res.estimatedError = r.phases.back().estimatedError;
        res.dgp = glare.dgp;
        res.evLx = glare.evLx;
        res.view = luminance(r.film);
        std::vector<float> se(res.view.Y.size());
        for (size_t i = 0; i < se.size(); ++i) se[i] = static_cast<float>(r.film.stdErrY(i));
        res.metrics = hud::measureHud(res.view.Y, se, regions, sf.hud->params,
                                      glare.veilingLuminanceCdM2, st.observer, st.criteria);

        io::writeFilmExr((out / res.image).string(), r.film,
                         io::renderAttributes(r, s, scene->camera(), c.label));
        io::writeFilmExr((out / res.fisheyeImage).string(), fr.film,
                         io::renderAttributes(fr, fishSettings, fishScene->camera(), c.label));
        analysis::writeFalseColorPng((out / res.falseColor).string(), res.view, {});
        io::LogContext lc{c.label,
                          (out / res.image).string(),
                          scene->camera().width(),
                          scene->camera().height(),
                          scene->triangleCount(),
                          scene->lights().size()};
        io::writeConvergenceLog((out / (stem + ".log.json")).string(), r, s, lc);
        results.push_back(std::move(res));

        io::writeTextFileAtomically((out / "summary.json").string(),
                                    study::studySummaryJson(st, results), "study summary");
        io::writeTextFileAtomically((out / "report.html").string(),
                                    study::studyReportHtml(st, results), "study report");
        if (!o.quiet)
            std::fprintf(stderr, "imphoton: study: %s\n",
                         study::studyFindings(st, {results.back()}).front().c_str());
    }
    if (results.empty()) {
        std::fprintf(stderr,
                     "imphoton: study interrupted before the first condition; "
                     "nothing written\n");
        return 130;
    }
    std::printf("study %s: %zu of %zu conditions\nsummary: %s\nreport:  %s\n", o.study.c_str(),
                results.size(), st.conditions.size(), (out / "summary.json").string().c_str(),
                (out / "report.html").string().c_str());
    return flags.stop ? 130 : 0;
}

}  // namespace

Runner addStudyCommand(CLI::App& app) {
    auto o = std::make_shared<StudyOptions>();
    CLI::App* c = app.add_subcommand(
        "study",
        "Run a HUD study: a base scene with a \"hud\" block and a list of conditions, each a set "
        "of\n"
        "parameter overrides (\"hud.pgu.led_luminance\": 200, \"environment\": null, ...). For "
        "each\n"
        "condition: the driver's view (OUT/NN-name.exr, false-colour .png, .log.json), a fisheye\n"
        "from the eye for glare (NN-name-fisheye.exr), symbol and spot luminance, contrast ratio\n"
        "and visibility level, DGP and the LED luminance range where the symbol passes and the\n"
        "spot is not noticed. OUT/summary.json and OUT/report.html are rewritten after every\n"
        "condition; Ctrl-C ends the study after the running phase and keeps what is done.");
    c->add_option("study", o->study, "Study file (JSON)")->required()->check(CLI::ExistingFile);
    c->add_option("-o,--output", o->output, "Output folder")->required();
    c->add_option("--time", o->timeS,
                  "Render time per condition in seconds, view and fisheye together (default: "
                  "the study's \"time\", else 20)")
        ->check(CLI::PositiveNumber);
    c->add_option("--method", o->method, "Integrator: auto (default), pt, pm or cpim")
        ->check(CLI::IsMember({"auto", "pt", "pm", "cpim"}));
    c->add_option("--seed", o->seed, "Random seed (default: the scene's)")
        ->check(CLI::NonNegativeNumber);
    c->add_option("--threads", o->threads, "Worker threads (default: all cores)")
        ->check(CLI::PositiveNumber);
    c->add_flag("-q,--quiet", o->quiet, "No progress output");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli

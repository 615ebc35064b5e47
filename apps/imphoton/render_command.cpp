// imphoton render SCENE.json: render a scene to an EXR (R, G, B, Y in cd/m², Y.stderr),
// a PNG preview beside it and a JSON convergence log.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "commands.h"
#include "imphoton/core/error.h"
#include "imphoton/hud/hud_regions.h"
#include "imphoton/io/convergence_log.h"
#include "imphoton/io/exr.h"
#include "imphoton/io/png.h"
#include "imphoton/io/radiance_hdr.h"
#include "imphoton/io/render_state.h"
#include "imphoton/io/text_file.h"
#include "imphoton/render/method_registry.h"
#include "imphoton/render/render_overrides.h"
#include "interrupt.h"
#include "mpi_session.h"
#include "progress.h"

namespace imphoton::cli {

namespace {

struct RenderOptions {
    std::string scene;
    std::string output;
    std::string log;
    RenderOverrides render;
    int width = 0, height = 0;
    std::string reference;
    double referenceTarget = 0;
    std::string referenceRegion;
    bool quiet = false;
    double checkpointS = 60;
    std::string resume;
};

std::string replaceExtension(const std::string& path, const std::string& ext) {
    std::filesystem::path p(path);
    p.replace_extension(ext);
    return p.string();
}

// --reference: the image the render's error is measured against (rank 0 reads it).
void readReference(const RenderOptions& o, const CameraDesc& camera, RenderSettings* s) {
    const io::ExrLuminance ref = io::readExrLuminance(o.reference);
    if (ref.width != camera.width || ref.height != camera.height)
        throw InputError(o.reference + ": reference is " + std::to_string(ref.width) + " x " +
                         std::to_string(ref.height) + " pixels, the render " +
                         std::to_string(camera.width) + " x " + std::to_string(camera.height));
    s->referenceY = std::make_shared<const std::vector<float>>(ref.Y);
    if (ref.Ystderr.size() == ref.Y.size())
        s->referenceStdErr = std::make_shared<const std::vector<float>>(ref.Ystderr);
    s->referenceTarget = o.referenceTarget;
}

// --reference-region: a HUD's region traced through its optics at the render's size
// (hud/hud_regions.h: "symbol", "spot" or "lcd", the two together), or a mask PNG.
std::shared_ptr<const std::vector<uint8_t>> readRegion(const RenderOptions& o, const Scene& scene,
                                                       const scenefile::SceneFile& sf) {
    const std::string& what = o.referenceRegion;
    const int w = scene.camera().width(), h = scene.camera().height();
    if (what == "symbol" || what == "spot" || what == "lcd") {
        if (!sf.hud)
            throw InputError("--reference-region " + what + ": " + o.scene +
                             " has no 'hud' block (give a mask PNG instead)");
        const hud::HudRegions r = hud::traceRegions(scene, *sf.hud);
        auto m = std::make_shared<std::vector<uint8_t>>(r.symbol.size(), 0);
        for (size_t i = 0; i < m->size(); ++i)
            (*m)[i] = what == "symbol" ? r.symbol[i]
                      : what == "spot" ? r.spot[i]
                                       : static_cast<uint8_t>(r.symbol[i] || r.spot[i]);
        if (std::none_of(m->begin(), m->end(), [](uint8_t v) { return v != 0; }))
            throw InputError("--reference-region " + what + ": no pixel of the " +
                             std::to_string(w) + " x " + std::to_string(h) +
                             " image lies wholly inside the HUD's " + what);
        return m;
    }
    io::Mask mask = io::readMask(what);
    if (mask.width != w || mask.height != h)
        throw InputError(what + ": mask is " + std::to_string(mask.width) + " x " +
                         std::to_string(mask.height) + " pixels, the render " + std::to_string(w) +
                         " x " + std::to_string(h));
    return std::make_shared<const std::vector<uint8_t>>(std::move(mask.inside));
}

// The scene file's and the build's warnings, the luminaires and the environment it resolved.
void announce(const scenefile::SceneFile& sf, const SceneBuildReport& report, bool quiet,
              const MpiSession& mpi) {
    for (const auto& w : sf.warnings) std::fprintf(stderr, "imphoton: warning: %s\n", w.c_str());
    for (const auto& w : report.warnings)
        std::fprintf(stderr, "imphoton: warning: %s\n", w.c_str());
    if (!quiet)
        for (const auto& l : sf.luminaires)
            std::fprintf(stderr, "imphoton: luminaire %s\n", l.c_str());
    if (!sf.environmentSummary.empty() && !quiet)
        std::fprintf(stderr, "imphoton: environment: %s\n", sf.environmentSummary.c_str());
    if (!quiet && mpi.distributed())
        std::fprintf(stderr, "imphoton: %d ranks render the phases, rank 0 writes\n", mpi.size());
}

// Where the render writes: -o OUT.exr (default: SCENE.exr in the working folder), or
// -o OUT.hdr for a Radiance picture with the EXR beside it (it alone keeps the error bars);
// the PNG preview beside the EXR, the log beside it unless --log says otherwise.
struct OutputPaths {
    std::string exr, hdr, png, log;
    explicit OutputPaths(const RenderOptions& o) {
        exr = o.output.empty() ? std::filesystem::path(o.scene).stem().string() + ".exr" : o.output;
        if (std::string ext = std::filesystem::path(exr).extension().string();
            ext == ".hdr" || ext == ".pic") {
            hdr = exr;
            exr = replaceExtension(exr, ".exr");
        }
        png = replaceExtension(exr, ".png");
        log = o.log.empty() ? replaceExtension(exr, ".log.json") : o.log;
    }
};

// The one-line result, the warnings and where the files are.
void printSummary(const std::string& scene, const RenderResult& r, const OutputPaths& paths) {
    const PhaseRecord& last = r.phases.back();
    const std::string resumedNote =
        r.resumedPhases > 0 ? " (" + std::to_string(r.resumedPhases) + " resumed)" : "";
    // The photon methods' error has a noise and a bias part (Film::relativeBias).
    char parts[96] = "";
    if (r.film.hasBias() && std::isfinite(last.estimatedError))
        std::snprintf(parts, sizeof parts, " (noise %.3g %%, bias %.3g %%)",
                      100.0 * last.noiseError, 100.0 * last.biasError);
    std::printf(
        "rendered %s with %s: %d phases%s, %d spp, %.2f s, estimated error %.3g %%%s (%s)\n",
        scene.c_str(), r.method.c_str(), last.phase, resumedNote.c_str(), last.samplesPerPixel,
        r.totalTimeS, 100.0 * last.estimatedError, parts, r.stopReason.c_str());
    for (const std::string& w : r.warnings) std::printf("warning: %s\n", w.c_str());
    if (r.droppedSamples > 0)
        std::printf("warning: %llu samples were NaN/Inf/negative and dropped\n",
                    static_cast<unsigned long long>(r.droppedSamples));
    std::printf("luminance image: %s\n", paths.exr.c_str());
    if (!paths.hdr.empty()) std::printf("Radiance picture: %s\n", paths.hdr.c_str());
    std::printf("preview:         %s\nconvergence log: %s\n", paths.png.c_str(), paths.log.c_str());
}

int run(const RenderOptions& o) {
    // Under MPI the ranks share the phases (core/process_team.h): every rank builds the scene,
    // rank 0 alone reads the reference and the state, reports and writes.
    const MpiSession& mpi = MpiSession::current();
    const bool leader = mpi.leader();
    const bool quiet = o.quiet || !leader;
    scenefile::SceneFile sf = scenefile::loadSceneFile(o.scene, meshLoader());
    if (o.width > 0) sf.scene.camera.width = o.width;
    if (o.height > 0) sf.scene.camera.height = o.height;
    RenderSettings s = sf.render;
    applyOverrides(o.render, &s);
    if (mpi.distributed())
        s.team = std::shared_ptr<const ProcessTeam>(&mpi, [](const ProcessTeam*) {});
    if (!o.reference.empty() && leader) readReference(o, sf.scene.camera, &s);

    SceneBuildReport report;
    auto scene = Scene::build(sf.scene, &report);
    if (sf.hud) hud::verifyHud(*scene, *sf.hud, o.scene);
    if (!o.referenceRegion.empty()) {
        if (o.reference.empty()) throw InputError("--reference-region: needs --reference");
        if (leader) s.referenceRegion = readRegion(o, *scene, sf);
    }
    if (leader) announce(sf, report, quiet, mpi);

    const OutputPaths paths(o);
    const std::string &out = paths.exr, &hdr = paths.hdr, &png = paths.png, &log = paths.log;
    if (const auto dir = std::filesystem::path(out).parent_path(); !dir.empty() && leader)
        std::filesystem::create_directories(dir);

    const Camera& cam = scene->camera();
    // Writes the EXR, the preview and the log (each atomically): at the end, and every
    // --checkpoint seconds during the render so that a killed run loses little.
    auto writeOutputs = [&](const RenderResult& r) {
        const io::ExrAttributes attrs = io::renderAttributes(r, s, cam, o.scene);
        io::writeFilmExr(out, r.film, attrs);
        if (!hdr.empty())
            io::writeRadianceHdr(hdr, r.film, attrs, io::radianceView(sf.scene.camera));
        io::writePreviewPng(png, r.film);
        io::LogContext lc{o.scene,
                          out,
                          cam.width(),
                          cam.height(),
                          scene->triangleCount(),
                          scene->lights().size(),
                          sf.luminaires};
        io::writeConvergenceLog(log, r, s, lc);
    };
    // --resume: the run's state, read back when the file exists and kept with the outputs.
    io::RunIdentity identity;
    std::optional<RenderResult> resumed;
    if (!o.resume.empty()) {
        identity =
            io::runIdentity(s, std::string(chooseMethod(s.method, scene->transport()).method->name),
                            cam.width(), cam.height(), io::readTextFile(o.scene, "scene file"));
        if (std::filesystem::exists(o.resume) && leader) {
            resumed = io::readRenderState(o.resume, identity);
            if (!quiet)
                std::fprintf(stderr, "imphoton: resuming %s: %d phases, %.1f s done\n",
                             o.resume.c_str(), resumed->film.phases(), resumed->totalTimeS);
        }
    }
    auto writeAll = [&](const RenderResult& r) {
        writeOutputs(r);
        if (!o.resume.empty()) io::writeRenderState(o.resume, r, identity);
    };
    InterruptFlags flags;
    auto guard = std::make_unique<InterruptGuard>(&flags);
    Progress progress(!quiet);
    double lastCheckpoint = resumed ? resumed->totalTimeS : 0;
    RenderResult r = render(
        *scene, s, &flags,
        [&](const RenderResult& rr, const RenderSettings& ss) {
            progress.update(rr, ss);
            if (o.checkpointS > 0 && rr.phases.back().timeS - lastCheckpoint >= o.checkpointS) {
                writeAll(rr);
                lastCheckpoint = rr.phases.back().timeS;
            }
        },
        resumed ? &*resumed : nullptr);
    progress.finish();
    guard.reset();
    if (!leader) return 0;

    if (r.phases.empty()) {
        std::fprintf(stderr,
                     "imphoton: interrupted before the first phase completed; nothing written\n");
        return 130;
    }

    writeAll(r);

    printSummary(o.scene, r, paths);
    return flags.stop ? 130 : 0;
}

}  // namespace

Runner addRenderCommand(CLI::App& app) {
    auto o = std::make_shared<RenderOptions>();
    CLI::App* c = app.add_subcommand(
        "render",
        "Render a scene file to a luminance image.\n"
        "Writes OUT.exr (float channels R, G, B and Y in cd/m², Y.stderr = the error bar of Y:\n"
        "its standard error over the phases, widened by Student's t while they are few; pm and\n"
        "cpim add Y.bias, the estimated density-estimation bias of Y, signed), a tone-mapped\n"
        "OUT.png beside it, and a JSON convergence log (per phase estimated_error, and its\n"
        "noise_error and bias_error parts: estimated_error² = noise_error² + bias_error²).\n"
        "Stops at the first of --time, --target-error, --spp and --phases (defaults from the\n"
        "scene's \"render\" block; with no limit at all, 16 phases). Ctrl-C (or SIGTERM)\n"
        "finishes the running phase and writes; twice stops now. Outputs are also written every\n"
        "--checkpoint seconds.");
    c->add_option("scene", o->scene, "Scene file (JSON)")->required()->check(CLI::ExistingFile);
    c->add_option("-o,--output", o->output,
                  "Output EXR (default: SCENE-STEM.exr in the current folder); OUT.hdr (or "
                  ".pic) writes a Radiance RGBE picture (W/(sr m²) at 179 lm/W, EXPOSURE=1, "
                  "a VIEW= line of the camera: evalglare reads a fisheye as it is) and the "
                  "EXR beside it");
    c->add_option("--log", o->log, "Convergence log JSON (default: OUT.log.json)");
    c->add_option("--method", o->render.method, methodHelp())
        ->check(CLI::IsMember(methodChoices()));
    c->add_option("--light-paths", o->render.lightPaths,
                  "pm/cpim: light paths per phase; 0 (the default) = auto: balanced every phase "
                  "against the camera samples from each side's measured variance and cost "
                  "(the log's light_balance; needs >= 2 samples per phase, else N_L = camera "
                  "samples)")
        ->check(nonNegative());
    c->add_option("--guide-light-paths", o->render.guideLightPaths,
                  "cpim: aim a second stream of sun and sky light paths at the imphotons "
                  "(render.guide_light_paths): true, false, or auto (the default, which leaves it "
                  "off: in the open scenes measured, letting the camera paths go on past "
                  "starved imphotons converged faster)")
        ->check(CLI::IsMember({"auto", "true", "false"}));
    c->add_option("--time", o->render.timeS,
                  "Wall-time budget in seconds (no new phase starts past it)")
        ->check(nonNegative());
    c->add_option(
         "--target-error", o->render.targetError,
         "Stop when the image's estimated relative error (RMS over lit pixels of the error "
         "bars, with pm's and cpim's bias in quadrature) falls to this, e.g. 0.01 for 1 %")
        ->check(nonNegative());
    c->add_option("--spp", o->render.spp, "Stop after this many samples per pixel in total")
        ->check(nonNegative());
    c->add_option("--phases", o->render.phases, "Stop after this many phases")
        ->check(nonNegative());
    c->add_option("--samples-per-phase", o->render.samplesPerPhase,
                  "Samples per pixel in each phase (default 4)")
        ->check(positive());
    c->add_option("--seed", o->render.seed,
                  "Random seed (same seed, same image, whatever the thread count)")
        ->check(nonNegative());
    c->add_option("--threads", o->render.threads, "Worker threads (default: all cores)")
        ->check(positive());
    c->add_option("--width", o->width, "Image width in pixels (overrides the scene)")
        ->check(positive());
    c->add_option("--height", o->height, "Image height in pixels (overrides the scene)")
        ->check(positive());
    c->add_option(
         "--reference", o->reference,
         "Reference EXR of the same size: the log then records the true error of every phase "
         "(reference_error, reference_relmse, and with its Y.stderr channel "
         "reference_relmse_excess: the relMSE less the reference's own noise)")
        ->check(CLI::ExistingFile);
    c->add_option(
         "--checkpoint", o->checkpointS,
         "Write the outputs every S seconds while rendering (default 60; 0 = only at the end)")
        ->check(nonNegative());
    c->add_option("--reference-region", o->referenceRegion,
                  "With --reference: also record the true error over a region alone "
                  "(reference_region_error): symbol, spot (the LCD's dark area seen through the "
                  "optics) or lcd (both) of a HUD scene, or a mask PNG (non-black pixels inside)");
    c->add_option("--reference-target", o->referenceTarget,
                  "With --reference: stop once the mean relative error against it is at most this, "
                  "over --reference-region too when given (time-to-error measurements)")
        ->check(nonNegative());
    c->add_option(
        "--resume", o->resume,
        "Keep the run's state in STATE (with the outputs, every --checkpoint seconds and at the "
        "end); if STATE exists, go on with the run it holds: the limits count its phases and "
        "time, and the image equals an uninterrupted run's bit for bit. Refused when the scene "
        "file or a setting that decides the phases (size, method, seed, samples per phase, "
        "photon settings) differs");
    c->add_flag("-q,--quiet", o->quiet, "No progress line");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli

// imphoton study STUDY.json -o OUT: renders each condition of a HUD study (the driver's view,
// and a fisheye from the eye for glare), measures symbol and spot against their backgrounds,
// and writes per condition an EXR, a false-colour PNG and a log, plus summary.json and
// report.html — rewritten after every condition, so an interrupted study keeps what it did.
#include <cstdio>
#include <memory>

#include "commands.h"
#include "imphoton/study/run_study.h"
#include "interrupt.h"
#include "mpi_session.h"
#include "progress.h"

namespace imphoton::cli {

namespace {

struct StudyOptions {
    std::string study, output;
    double timeS = -1;
    int phases = 0;
    RenderOverrides render;
    bool quiet = false;
    bool resume = false;
};

int run(const StudyOptions& o) {
    // Under MPI the ranks share the conditions (core/process_team.h); rank 0 reports.
    const MpiSession& mpi = MpiSession::current();
    const bool quiet = o.quiet || !mpi.leader();
    InterruptFlags flags;
    InterruptGuard guard(&flags);
    std::unique_ptr<Progress> progress;
    study::StudyRunOptions opt;
    opt.outputDir = o.output;
    opt.timeS = o.timeS;
    opt.phases = o.phases;
    opt.render = o.render;
    if (mpi.distributed()) opt.team = &mpi;
    opt.meshLoader = meshLoader();
    opt.interrupt = &flags;
    opt.resume = o.resume;
    if (!quiet)
        opt.onMessage = [](const std::string& m) {
            std::fprintf(stderr, "imphoton: study: %s\n", m.c_str());
        };
    opt.onPhase = [&](const RenderResult& rr, const RenderSettings& ss) {
        if (!progress) progress = std::make_unique<Progress>(!quiet);
        progress->update(rr, ss);
    };
    opt.onRenderEnd = [&] {
        if (progress) progress->finish();
        progress.reset();
    };
    if (!quiet && mpi.distributed())
        std::fprintf(stderr, "imphoton: study: %d ranks share the conditions, rank 0 reports\n",
                     mpi.size());
    const study::StudyRun r = study::runStudy(o.study, opt);
    if (!mpi.leader()) return 0;
    if (r.results.empty()) {
        std::fprintf(stderr,
                     "imphoton: study interrupted before the first condition; "
                     "nothing written\n");
        return 130;
    }
    const std::string kept = r.resumedConditions
                                 ? " (" + std::to_string(r.resumedConditions) + " kept from before)"
                                 : "";
    std::printf("study %s: %zu of %zu conditions%s\nsummary: %s\nreport:  %s\n", o.study.c_str(),
                r.results.size(), r.study.conditions.size(), kept.c_str(), r.summaryPath.c_str(),
                r.reportPath.c_str());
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
        "condition; Ctrl-C ends the study after the running phase and keeps what is done.\n"
        "Under mpirun the ranks share the conditions, handed out the largest first to whichever\n"
        "rank is free; rank 0 writes the summary and the report in condition order.");
    c->add_option("study", o->study, "Study file (JSON)")->required()->check(CLI::ExistingFile);
    c->add_option("-o,--output", o->output, "Output folder")->required();
    c->add_option("--time", o->timeS,
                  "Render time per condition in seconds, view and fisheye together (default: "
                  "the study's \"time\", else 20)")
        ->check(positive());
    c->add_option("--phases", o->phases,
                  "Render this many phases for the view and as many for the fisheye of every "
                  "condition instead of a time: the study's numbers then do not depend on the "
                  "machine, its load or the number of MPI ranks")
        ->check(positive());
    c->add_option("--method", o->render.method, methodHelp())
        ->check(CLI::IsMember(methodChoices()));
    c->add_option("--seed", o->render.seed, "Random seed (default: the scene's)")
        ->check(nonNegative());
    c->add_option("--threads", o->render.threads, "Worker threads (default: all cores)")
        ->check(positive());
    c->add_flag("--resume", o->resume,
                "Keep the conditions an earlier run of the same study and settings finished in "
                "OUT (each leaves NN-name.result.json) and render only the rest: an interrupted "
                "study goes on at its first unfinished condition. A condition whose study file, "
                "scene, time, method or seed has changed since is rendered again");
    c->add_flag("-q,--quiet", o->quiet, "No progress output");
    return [o] { return run(*o); };
}

}  // namespace imphoton::cli

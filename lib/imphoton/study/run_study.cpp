#include "imphoton/study/run_study.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <optional>

#include "imphoton/analysis/false_color.h"
#include "imphoton/analysis/glare.h"
#include "imphoton/core/error.h"
#include "imphoton/core/process_team.h"
#include "imphoton/hud/hud_polarization.h"
#include "imphoton/hud/hud_regions.h"
#include "imphoton/io/convergence_log.h"
#include "imphoton/io/exr.h"
#include "imphoton/io/png.h"
#include "imphoton/io/text_file.h"
#include "imphoton/study/condition_result.h"
#include "imphoton/sun/sun_view.h"
#include "imphoton/sun/sunload_map.h"

namespace imphoton::study {

namespace {

namespace fs = std::filesystem;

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

// "03-night-led-200": the file names of a condition's outputs.
std::string conditionStem(size_t index, const StudyCondition& c) {
    return std::string(index + 1 < 10 ? "0" : "") + std::to_string(index + 1) + "-" + slug(c.name);
}

// A film's per-pixel mean luminance (clamped at 0: noise can make it negative) or its
// standard error, as an image for the analysis.
analysis::LuminanceImage filmImage(const Film& f, bool stdErr) {
    analysis::LuminanceImage img;
    img.width = f.width();
    img.height = f.height();
    img.Y.resize(static_cast<size_t>(img.width) * img.height);
    for (size_t i = 0; i < img.Y.size(); ++i)
        img.Y[i] = static_cast<float>(stdErr ? f.stdErrY(i) : std::max(0.0, f.meanY(i)));
    return img;
}
analysis::LuminanceImage luminance(const Film& f) {
    return filmImage(f, false);
}
analysis::LuminanceImage luminanceStdErr(const Film& f) {
    return filmImage(f, true);
}

// One condition's two renders: the driver's view and the fisheye from the eye.
struct ConditionRenders {
    scenefile::SceneFile file;
    std::unique_ptr<Scene> scene, fishScene;
    RenderSettings settings, fishSettings;
    RenderResult view, fish;
    hud::HudRegions regions;
    std::optional<sun::SunView> sunView;  ///< the solar disc from the eye, when there is a sun
};

// "In view": at least half the disc open to the eye, its centre inside the fisheye.
bool sunInView(const sun::SunView& v) {
    return v.visibleFraction >= 0.5 && v.angleFromViewDeg < 90;
}

// Refuses a condition whose expectation of the sun the scene does not meet, before it costs
// a render.
void checkSunExpectation(const StudyCondition& c, const ConditionRenders& cr) {
    if (!c.expectSunInView) return;
    char buf[256];
    if (!cr.sunView) {
        if (*c.expectSunInView)
            throw InputError(c.label +
                             ": the condition expects the sun in view, but its scene has no "
                             "sun (no environment, or the sun below the horizon)");
        return;
    }
    const sun::SunView& v = *cr.sunView;
    if (sunInView(v) == *c.expectSunInView) return;
    // Object names carry the scene's label ("<label>: objects[7] (building 1)") for messages.
    std::string blocker = v.blocker;
    if (blocker.rfind(c.label + ": ", 0) == 0) blocker.erase(0, c.label.size() + 2);
    std::snprintf(buf, sizeof buf, "visible fraction %.3f, %.1f deg from the line of sight",
                  v.visibleFraction, v.angleFromViewDeg);
    if (*c.expectSunInView)
        throw InputError(c.label + ": the condition expects the sun in view, but the solar disc " +
                         (v.angleFromViewDeg >= 90
                              ? "is outside the fisheye, more than 90 deg from the line of sight"
                          : blocker.empty() ? "is hidden from the eye"
                                            : "is hidden from the eye behind " + blocker) +
                         " (" + buf +
                         "; in view means at least half the disc open, inside the fisheye)");
    throw InputError(c.label +
                     ": the condition expects the sun out of view, but the solar disc "
                     "is open to the eye (" +
                     buf + ")");
}

// The solar disc as the fisheye's glare analysis adds it (the fisheye renders without it).
std::vector<analysis::DiscSource> sunDiscs(const ConditionRenders& cr) {
    if (!cr.sunView || cr.sunView->visibleFraction <= 0) return {};
    const Vec3 d = cr.fishScene->camera().frame().toLocal(cr.sunView->direction);
    return {{Vec3d{d.x, d.y, d.z}, cr.sunView->luminanceCdM2, cr.sunView->solidAngleSr}};
}

// False when interrupted before either render had a phase.
bool renderCondition(const Study& st, const StudyCondition& c, size_t index,
                     const StudyRunOptions& o, ConditionRenders* cr) {
    cr->file = scenefile::parseScene(c.sceneText, c.label, st.baseDir, o.meshLoader);
    const scenefile::SceneFile& sf = cr->file;
    if (!sf.hud) throw InputError(c.label + ": the scene has no 'hud' block");
    cr->scene = Scene::build(sf.scene);
    hud::verifyHud(*cr->scene, *sf.hud, c.label);
    cr->regions = hud::traceRegions(*cr->scene, *sf.hud);
    const Camera& eye = cr->scene->camera();
    if (const SunLight* sun = sun::findSun(*cr->scene))
        cr->sunView = sun::viewSun(*cr->scene, *sun, eye.position(), eye.frame().n);
    if (cr->sunView && sf.hud->params.sunglasses) {
        // The disc as the eye sees it through polarized sunglasses (sunlight is unpolarized).
        const double t = hud::sunglassesUnpolarizedTransmittance(sf.hud->params);
        cr->sunView->luminanceCdM2 *= t;
        cr->sunView->eyeIlluminanceLx *= t;
    }
    checkSunExpectation(c, *cr);
    if (o.onMessage)
        o.onMessage(std::string("[") + std::to_string(index + 1) + "/" +
                    std::to_string(st.conditions.size()) + "] " + c.name +
                    (sf.environmentSummary.empty() ? "" : " — " + sf.environmentSummary));

    // The study's time alone stops each render.
    const double timeS = o.timeS > 0 ? o.timeS : st.timeS;
    RenderOverrides ov = o.render;
    ov.targetError = 0;
    ov.spp = 0;
    ov.phases = o.phases > 0 ? o.phases : 0;
    ov.timeS = o.phases > 0 ? 0 : timeS * (1 - st.glareTimeFraction);
    cr->settings = sf.render;
    applyOverrides(ov, &cr->settings);
    cr->view = render(*cr->scene, cr->settings, o.interrupt,
                      [&o](const RenderResult& r, const RenderSettings& s) {
                          if (o.onPhase) o.onPhase(r, s);
                          if (o.onAnyPhase) o.onAnyPhase();
                      });
    if (o.onRenderEnd) o.onRenderEnd();
    if (cr->view.phases.empty()) return false;

    // Glare from the eye: a fisheye along the look-down ray.
    SceneDescription fish = sf.scene;
    fish.camera.type = CameraType::Fisheye;
    fish.camera.projection = FisheyeProjection::Equidistant;
    fish.camera.fovDeg = 180;
    fish.camera.width = fish.camera.height = st.fisheyeSize;
    // The disc is added to the glare analysis exactly (sunDiscs), however small against a pixel.
    fish.cameraSeesSunDisc = false;
    cr->fishScene = Scene::build(fish);
    cr->fishSettings = cr->settings;
    cr->fishSettings.timeS = o.phases > 0 ? 0 : timeS * st.glareTimeFraction;
    cr->fish = render(*cr->fishScene, cr->fishSettings, o.interrupt,
                      [&o](const RenderResult&, const RenderSettings&) {
                          if (o.onAnyPhase) o.onAnyPhase();
                      });
    return !cr->fish.phases.empty();
}

// The sun's reflex: the sunlight the optics bring onto the LCD (caustic photons through the
// whole scene, its shade included), which the panel's diffuse reflectance sends back out
// through the same optics to the eye.
void measureSunReflex(const ConditionRenders& cr, uint64_t seed, StudyResult* res) {
    const SunLight* sunLight = sun::findSun(*cr.scene);
    if (!sunLight || !cr.file.hud) return;
    // The condition's own scene: its street shades the LCD too.
    const sun::HudLcd h = sun::hudLcd(*cr.file.hud, cr.scene->origin());
    sun::LoadSettings ls;
    ls.photons = 200000;
    ls.seed = seed;
    const sun::ReceiverLoad l =
        sun::sunOnReceiver(*cr.scene, h.lcd, h.aim, sunLight->direction, ls, 0);
    // The reflex reaches the eye by the windshield, through sunglasses if worn.
    const double en = cr.sunView->normalIlluminanceLx *
                      hud::sunglassesReflexFactor(cr.file.hud->params, cr.file.hud->optics);
    res->sunLcdIlluminanceLx = l.mean * cr.sunView->normalIlluminanceLx;
    res->sunReflexCdM2 = l.mean * en * h.reflexPerLx;
    res->sunReflexStdErrCdM2 = l.meanStdErr * en * h.reflexPerLx;
    res->sunReflexPeakCdM2 = l.peak * en * h.reflexPerLx;
}

// `between` (may be empty) is called between the longer steps (a shared study's leader
// answers the other ranks there).
StudyResult measureCondition(const Study& st, const StudyCondition& c, size_t index,
                             const ConditionRenders& cr, const std::function<void()>& between) {
    analysis::GlareOptions go;
    go.projection = analysis::Projection::Equidistant;
    go.fovDeg = 180;
    go.ageYears = st.observer.ageYears;
    go.discs = sunDiscs(cr);
    const analysis::GlareResult glare = analysis::analyseGlare(luminance(cr.fish.film), go);

    const scenefile::SceneFile& sf = cr.file;
    const std::string stem = conditionStem(index, c);
    StudyResult res;
    res.name = c.name;
    res.image = stem + ".exr";
    res.falseColor = stem + ".png";
    res.fisheyeImage = stem + "-fisheye.exr";
    res.method = cr.view.method;
    res.environment = sf.environmentSummary.empty() ? "none" : sf.environmentSummary;
    res.ledLuminance = sf.hud->params.ledLuminance;
    res.blackLevel = 1.0 / sf.hud->params.contrastRatio;
    res.timeS = cr.view.totalTimeS + cr.fish.totalTimeS;
    res.estimatedError = cr.view.phases.back().estimatedError;
    res.dgp = glare.dgp;
    res.evLx = glare.evLx;
    res.evStdErrLx = analysis::eyeIlluminanceStdErr(luminanceStdErr(cr.fish.film), go);
    if (cr.sunView) {
        res.sunVisibleFraction = cr.sunView->visibleFraction;
        res.sunEyeIlluminanceLx = cr.sunView->eyeIlluminanceLx;
        res.sunAngleFromViewDeg = cr.sunView->angleFromViewDeg;
        if (between) between();
        measureSunReflex(cr, cr.settings.seed, &res);
        if (between) between();
    } else if (sf.solarDirection) {
        const Vec3 v = cr.scene->camera().frame().n;
        res.sunAngleFromViewDeg =
            std::acos(
                std::clamp(dot(normalize(*sf.solarDirection), Vec3d{v.x, v.y, v.z}), -1.0, 1.0)) *
            180 / std::numbers::pi;
    }
    res.view = luminance(cr.view.film);
    res.metrics =
        hud::measureHud(res.view.Y, luminanceStdErr(cr.view.film).Y, cr.regions, sf.hud->params,
                        glare.veilingLuminanceCdM2, st.observer, st.criteria);
    return res;
}

void writeCondition(const fs::path& out, const StudyCondition& c, const StudyResult& res,
                    const ConditionRenders& cr) {
    const std::string stem = fs::path(res.image).stem().string();
    io::writeFilmExr((out / res.image).string(), cr.view.film,
                     io::renderAttributes(cr.view, cr.settings, cr.scene->camera(), c.label));
    io::writeFilmExr(
        (out / res.fisheyeImage).string(), cr.fish.film,
        io::renderAttributes(cr.fish, cr.fishSettings, cr.fishScene->camera(), c.label));
    io::writePng((out / res.falseColor).string(), analysis::falseColorImage(res.view, {}),
                 "false-colour image");
    const Camera& cam = cr.scene->camera();
    io::LogContext lc{c.label,
                      (out / res.image).string(),
                      cam.width(),
                      cam.height(),
                      cr.scene->triangleCount(),
                      cr.scene->lights().size(),
                      {}};
    io::writeConvergenceLog((out / (stem + ".log.json")).string(), cr.view, cr.settings, lc);
}

std::string resultPath(const StudyRunOptions& o, size_t ci, const StudyCondition& c) {
    return (fs::path(o.outputDir) / (conditionStem(ci, c) + ".result.json")).string();
}

// A condition an earlier run of the same study and settings finished (resume): its numbers
// as they were, its picture from its EXR. None when there is none.
std::optional<StudyResult> keptCondition(const Study& st, size_t ci, const StudyRunOptions& o) {
    const StudyCondition& c = st.conditions[ci];
    std::optional<StudyResult> saved =
        readConditionResult(resultPath(o, ci, c), conditionIdentity(st, c, o));
    if (!saved) return saved;
    const io::ExrLuminance e =
        io::readExrLuminance((fs::path(o.outputDir) / saved->image).string());
    saved->view = {e.width, e.height, e.Y};
    for (float& y : saved->view.Y) y = std::max(0.f, y);
    if (o.onMessage)
        o.onMessage(std::string("[") + std::to_string(ci + 1) + "/" +
                    std::to_string(st.conditions.size()) + "] " + c.name +
                    ": finished by an earlier run, kept");
    return saved;
}

// One condition rendered, measured and written (images, log, result file). None when
// interrupted before it rendered anything.
std::optional<StudyResult> renderedCondition(const Study& st, size_t ci, const StudyRunOptions& o) {
    const StudyCondition& c = st.conditions[ci];
    ConditionRenders cr;
    if (!renderCondition(st, c, ci, o, &cr)) return std::nullopt;
    StudyResult res = measureCondition(st, c, ci, cr, o.onAnyPhase);
    writeCondition(fs::path(o.outputDir), c, res, cr);
    if (o.onAnyPhase) o.onAnyPhase();
    // An interrupted condition keeps its images but is not finished: a resumed study renders
    // it again.
    if (!(o.interrupt && o.interrupt->stop))
        writeConditionResult(resultPath(o, ci, c), conditionIdentity(st, c, o), res);
    return res;
}

void writeSummary(const StudyRun& run) {
    io::writeTextFileAtomically(run.summaryPath, studySummaryJson(run.study, run.results),
                                "study summary");
    io::writeTextFileAtomically(run.reportPath, studyReportHtml(run.study, run.results),
                                "study report");
}

// A condition's result between ranks: its result file's text and its picture.
std::string encodeResult(const std::string& identity, const StudyResult& r) {
    const std::string text = conditionResultText(identity, r);
    std::string b;
    const auto put = [&b](const void* p, size_t n) { b.append(static_cast<const char*>(p), n); };
    const uint64_t n = text.size();
    put(&n, sizeof n);
    b += text;
    put(&r.view.width, sizeof r.view.width);
    put(&r.view.height, sizeof r.view.height);
    put(r.view.Y.data(), r.view.Y.size() * sizeof(float));
    return b;
}
StudyResult decodeResult(const std::string& b, const std::string& label,
                         const std::string& identity) {
    uint64_t n = 0;
    std::memcpy(&n, b.data(), sizeof n);
    std::optional<StudyResult> r = parseConditionResult(b.substr(sizeof n, n), label, identity);
    if (!r) throw InputError(label + ": a rank's result is for another run of the study");
    size_t at = sizeof n + n;
    std::memcpy(&r->view.width, b.data() + at, sizeof(int));
    std::memcpy(&r->view.height, b.data() + at + sizeof(int), sizeof(int));
    at += 2 * sizeof(int);
    r->view.Y.resize((b.size() - at) / sizeof(float));
    std::memcpy(r->view.Y.data(), b.data() + at, r->view.Y.size() * sizeof(float));
    return *r;
}

// The order in which the conditions are handed out: the largest first (the pixels of the
// view; with a time per condition they take about as long, and stay in the list's order).
std::vector<long> dealingOrder(const Study& st, const StudyRunOptions& o) {
    std::vector<std::pair<double, long>> cost;
    for (size_t ci = 0; ci < st.conditions.size(); ++ci) {
        const StudyCondition& c = st.conditions[ci];
        double work = 1;
        if (o.phases > 0) {
            const scenefile::SceneFile sf =
                scenefile::parseScene(c.sceneText, c.label, st.baseDir, o.meshLoader);
            work = static_cast<double>(sf.scene.camera.width) * sf.scene.camera.height;
        }
        cost.emplace_back(-work, static_cast<long>(ci));
    }
    std::stable_sort(cost.begin(), cost.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<long> order;
    for (const auto& [w, ci] : cost) order.push_back(ci);
    return order;
}

// The study shared by the ranks of o.team (core/process_team.h): the conditions not finished
// before, the largest first.
StudyRun runShared(StudyRun run, const StudyRunOptions& o) {
    const Study& st = run.study;
    const bool leader = o.team->rank() == 0;
    std::vector<std::optional<StudyResult>> byCondition(st.conditions.size());
    std::vector<long> order;
    if (leader)
        for (long ci : dealingOrder(st, o)) {
            // The conditions an earlier run finished stay with the leader (resume).
            if (o.resume) byCondition[ci] = keptCondition(st, static_cast<size_t>(ci), o);
            if (byCondition[ci])
                ++run.resumedConditions;
            else
                order.push_back(ci);
        }
    const auto interrupted = [&] { return o.interrupt && o.interrupt->stop; };
    const auto update = [&](long ci, StudyResult r, int rank) {
        if (o.onMessage)
            o.onMessage((rank > 0 ? "rank " + std::to_string(rank) + ": " : std::string()) +
                        studyFindings(st, {r}).front());
        byCondition[ci] = std::move(r);
        run.results.clear();
        for (const auto& x : byCondition)
            if (x) run.results.push_back(*x);
        writeSummary(run);
    };
    // The leader keeps its own results as they are; the others' travel as bytes (empty: the
    // condition was interrupted, not finished).
    std::optional<StudyResult> own;
    shareWork(
        *o.team, order,
        [&](long ci, const std::function<void()>& serve) -> std::string {
            StudyRunOptions mine = o;
            mine.onAnyPhase = [&] {
                if (o.onAnyPhase) o.onAnyPhase();
                serve();
            };
            own = renderedCondition(st, static_cast<size_t>(ci), mine);
            if (leader || !own || interrupted()) return {};
            return encodeResult(conditionIdentity(st, st.conditions[ci], o), *own);
        },
        [&](long ci, int rank, const std::string& bytes) {
            const StudyCondition& c = st.conditions[ci];
            if (rank == 0) {
                if (own) update(ci, std::move(*own), 0);
                return;
            }
            if (bytes.empty()) return;
            const std::string identity = conditionIdentity(st, c, o);
            StudyResult r = decodeResult(bytes, c.label, identity);
            // The result file beside the leader's outputs too (the folder may not be shared).
            writeConditionResult(resultPath(o, static_cast<size_t>(ci), c), identity, r);
            update(ci, std::move(r), rank);
        },
        interrupted);
    return run;
}

}  // namespace

StudyRun runStudy(const std::string& studyPath, const StudyRunOptions& o) {
    StudyRun run;
    run.study = loadStudy(studyPath);
    const Study& st = run.study;
    const fs::path out(o.outputDir);
    fs::create_directories(out);
    run.summaryPath = (out / "summary.json").string();
    run.reportPath = (out / "report.html").string();
    if (o.team && o.team->size() > 1) return runShared(std::move(run), o);
    for (size_t ci = 0; ci < st.conditions.size(); ++ci) {
        if (o.interrupt && o.interrupt->stop) break;
        std::optional<StudyResult> r;
        if (o.resume) r = keptCondition(st, ci, o);
        if (r)
            ++run.resumedConditions;
        else if (!(r = renderedCondition(st, ci, o)))
            break;
        run.results.push_back(std::move(*r));
        writeSummary(run);
        if (o.onMessage) o.onMessage(studyFindings(st, {run.results.back()}).front());
    }
    return run;
}

}  // namespace imphoton::study

#include "imphoton/render/renderer.h"

#include <cstdio>

#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "imphoton/core/error.h"
#include "imphoton/core/format.h"
#include "imphoton/core/stopwatch.h"
#include "imphoton/integrators/method_registry.h"
#include "imphoton/render/light_path_balance.h"
#include "imphoton/render/phase_wire.h"
#include "imphoton/scene/description.h"

namespace imphoton {

namespace {

void compareWithReference(const Film& film, const std::vector<float>& ref,
                          const std::vector<float>* refSe, PhaseRecord* rec) {
    double meanRef = 0;
    size_t n = 0;
    for (size_t i = 0; i < ref.size(); ++i)
        if (film.hasView(i) && ref[i] > 0) meanRef += double{ref[i]}, ++n;
    if (n == 0) return;
    meanRef /= static_cast<double>(n);
    const double eps2 = 1e-4 * meanRef * meanRef;
    double rel = 0, relMse = 0, refNoise = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
        if (!film.hasView(i) || !(ref[i] > 0)) continue;
        const double d = film.meanY(i) - double{ref[i]};
        const double norm = double{ref[i]} * double{ref[i]} + eps2;
        rel += std::fabs(d) / double{ref[i]};
        relMse += d * d / norm;
        if (refSe) refNoise += double{(*refSe)[i]} * double{(*refSe)[i]} / norm;
    }
    rec->referenceError = rel / static_cast<double>(n);
    rec->referenceRelMse = relMse / static_cast<double>(n);
    if (refSe) rec->referenceRelMseExcess = (relMse - refNoise) / static_cast<double>(n);
}

}  // namespace

void checkRenderSettings(const RenderSettings& s) {
    if (!isMethodName(s.method))
        throw InputError("render.method: unknown method '" + s.method + "' (expected " +
                         methodNameList() + ")");
    if (s.timeS < 0 || !std::isfinite(s.timeS))
        throw InputError("render.time: must be >= 0 seconds");
    if (s.targetError < 0 || !std::isfinite(s.targetError))
        throw InputError("render.target_error: must be >= 0");
    if (s.spp < 0) throw InputError("render.spp: must be >= 0");
    if (s.phases < 0) throw InputError("render.phases: must be >= 0");
    if (s.samplesPerPhase < 1) throw InputError("render.samples_per_phase: must be >= 1");
    if (s.phaseStride < 1 || s.phaseOffset >= s.phaseStride)
        throw InputError("render: phase offset " + std::to_string(s.phaseOffset) +
                         " must be below the phase stride " + std::to_string(s.phaseStride));
    if (s.threads < 0) throw InputError("render.threads: must be >= 0");
    if (s.maxDepth < 1) throw InputError("render.max_depth: must be >= 1");
    if (!(s.photon.radiusFactor > 0)) throw InputError("render.radius_factor: must be > 0");
    if (!(s.photon.imphotonRadiusFactor > 0))
        throw InputError("render.imphoton_radius_factor: must be > 0");
    if (!(s.photon.causticRadiusFactor > 0))
        throw InputError("render.caustic_radius_factor: must be > 0");
    if (!(s.photon.filterRadiusFactor >= 0))
        throw InputError("render.filter_radius_factor: must be >= 0 (0: no filtering)");
    if (!(s.photon.alpha > 0 && s.photon.alpha <= 1))
        throw InputError("render.alpha: must be in (0, 1]");
    if (s.photon.mergeDepth < 2) throw InputError("render.merge_depth: must be >= 2");
}

uint64_t lightPathsThatFit(uint64_t lightPaths, bool fixed, const MapMemory& m,
                           double budgetBytes) {
    const double need = static_cast<double>(lightPaths) * m.bytesPerLightPath;
    if (!(need > budgetBytes)) return lightPaths;
    const double fit = std::floor(budgetBytes / m.bytesPerLightPath);
    if (fixed || fit < 1) {
        char b[512];
        std::snprintf(b, sizeof b,
                      "render.light_paths_per_phase: %llu light paths would need about %s for "
                      "a phase's photon maps (%.0f bytes per light path, %s), more than the %s "
                      "they may use (80 %% of this machine's memory less the image's); at most "
                      "%.0f fit",
                      static_cast<unsigned long long>(lightPaths), formatGigabytes(need).c_str(),
                      m.bytesPerLightPath,
                      m.measured ? "as the last phase measured" : "about one photon record each",
                      formatGigabytes(budgetBytes).c_str(), std::max(0.0, fit));
        throw InputError(b);
    }
    return static_cast<uint64_t>(fit);
}

double estimateRemaining(const RenderResult& r, const RenderSettings& s) {
    if (r.phases.empty()) return -1;
    const PhaseRecord& last = r.phases.back();
    const double perPhase = last.timeS / last.phase;
    double best = std::numeric_limits<double>::infinity();
    if (s.timeS > 0) best = std::min(best, std::max(0.0, s.timeS - last.timeS));
    if (s.phases > 0) best = std::min(best, perPhase * std::max(0, s.phases - last.phase));
    if (s.spp > 0) {
        const int needed = (s.spp + s.samplesPerPhase - 1) / s.samplesPerPhase;
        best = std::min(best, perPhase * std::max(0, needed - last.phase));
    }
    if (s.targetError > 0 && std::isfinite(last.estimatedError) && last.estimatedError > 0 &&
        last.biasError < s.targetError) {
        // Noise ~ P^(-1/2): P_needed = P (noise / (what the bias leaves of the target))^2. The
        // bias shrinks slowly with the radii; taken as it is now (no estimate while it alone
        // exceeds the target).
        const double room =
            std::sqrt(s.targetError * s.targetError - last.biasError * last.biasError);
        const double pNeeded = last.phase * std::pow(last.noiseError / room, 2.0);
        best = std::min(
            best, perPhase * std::max(0.0, std::max<double>(s.minPhases, pNeeded) - last.phase));
    }
    return std::isfinite(best) ? best : -1;
}

uint32_t planBlockEnd(uint32_t phase) {
    constexpr uint32_t kLongest = 64;
    if (phase >= kLongest) return (phase / kLongest + 1) * kLongest;
    uint32_t end = 1;
    while (end <= phase) end *= 2;
    return end;
}

RenderResult render(const Scene& scene, const RenderSettings& settings, InterruptFlags* interrupt,
                    const PhaseCallback& onPhase, const RenderResult* resume) {
    checkRenderSettings(settings);
    if (settings.referenceY &&
        settings.referenceY->size() !=
            static_cast<size_t>(scene.camera().width()) * scene.camera().height())
        throw InputError("reference image: its size differs from the image being rendered");
    if (settings.referenceStdErr &&
        (!settings.referenceY || settings.referenceStdErr->size() != settings.referenceY->size()))
        throw InputError("reference image: its standard errors do not match its luminances");
    const MethodChoice choice = chooseMethod(settings.method, scene.transport());
    auto integrator = choice.method->make();
    const ProcessTeam* team = settings.team.get();
    const int ranks = team ? team->size() : 1;
    const bool leader = !team || team->rank() == 0;
    if (team && resume && !leader)
        throw std::logic_error("render: only the leader of a team resumes a run");

    std::optional<tbb::global_control> threads;
    if (settings.threads > 0)
        threads.emplace(tbb::global_control::max_allowed_parallelism,
                        static_cast<size_t>(settings.threads));

    const Camera& cam = scene.camera();
    RenderResult res;
    if (leader) res.film = Film(cam.width(), cam.height(), cam.viewMask());
    // Without any limit a render would never end: fall back to a modest fixed budget.
    RenderSettings s = settings;
    if (s.timeS <= 0 && s.targetError <= 0 && s.spp <= 0 && s.phases <= 0) s.phases = 16;

    // The photon methods' light paths per phase, unless the settings fix them.
    std::optional<LightPathBalance> balance;
    if (choice.method->balancesLightPaths && s.photon.lightPathsPerPhase == 0)
        balance.emplace(static_cast<uint64_t>(cam.width()) * cam.height() * s.samplesPerPhase);
    // What later phases depend on (the balance, the carried state) is renewed per plan block.
    const bool planned = balance || !integrator->initialCarried().empty();
    res.integratorState = integrator->initialCarried();

    if (resume) {
        if (resume->method != choice.method->name)
            throw InputError("resume: the saved run used method " + resume->method + ", not " +
                             std::string(choice.method->name));
        if (resume->film.width() != cam.width() || resume->film.height() != cam.height())
            throw InputError("resume: the saved run is " + std::to_string(resume->film.width()) +
                             " x " + std::to_string(resume->film.height()) + " pixels, not " +
                             std::to_string(cam.width()) + " x " + std::to_string(cam.height()));
        if (static_cast<size_t>(resume->film.phases()) != resume->phases.size())
            throw InputError("resume: the saved film and phase records disagree");
        res = *resume;
        res.warnings.clear();
        res.stopReason.clear();
        res.resumedPhases = static_cast<int>(resume->phases.size());
        if (balance)
            balance->restore(resume->balanceState);
        else if (!resume->balanceState.empty())
            throw InputError("resume: the saved run balanced its light paths, this one fixes them");
        integrator->checkCarried(resume->integratorState);
        if (!res.phases.empty()) integrator->checkCarried(resume->blockPlan.carried);
    }
    res.method = std::string(choice.method->name);
    res.methodReason = choice.reason;
    if (scene.transport().polarized) res.polarization = scene.transport().polarizedReason;
    res.passes = choice.method->passes(scene.transport(), s.photon);

    // A resumed run's clock goes on from the earlier run's time.
    const Stopwatch clock(resume ? resume->totalTimeS : 0.0);
    auto elapsed = [&] { return clock.seconds(); };

    // Which limit the run has reached after a phase (empty: none), that phase being the last
    // of `rounds` rounds so far (a round: the phases the ranks render at once; one phase on
    // one process).
    auto limitReached = [&](const PhaseRecord& rec, int rounds) -> std::string {
        if (s.targetError > 0 && rec.phase >= s.minPhases && rec.estimatedError <= s.targetError)
            return "target error reached";
        if (s.referenceTarget > 0 && rec.referenceError <= s.referenceTarget)
            return "reference error reached";
        if (s.phases > 0 && rec.phase >= s.phases) return "phase count reached";
        if (s.spp > 0 && rec.samplesPerPixel >= s.spp) return "samples per pixel reached";
        // Do not start a round that would end past the budget.
        if (s.timeS > 0 && rounds > 0 && timeBudgetReached(rec.timeS, rounds, s.timeS))
            return "time budget reached";
        return {};
    };
    int rounds = static_cast<int>(res.phases.size());  // a resumed run's: one phase each
    if (resume && !res.phases.empty()) res.stopReason = limitReached(res.phases.back(), rounds);

    // What the photon maps may take, and what they took per light path.
    const double mapBudget =
        s.mapMemoryBytes >= 0
            ? s.mapMemoryBytes
            : 0.8 * physicalMemoryBytes() -
                  kBytesPerPixel * static_cast<double>(cam.width()) * cam.height();
    MapMemory mapMemory;
    uint64_t cappedAt = 0;
    // The light paths of a block's phases (0: the settings').
    auto blockLightPaths = [&] {
        uint64_t nL = balance ? balance->next() : s.photon.lightPathsPerPhase;
        if (choice.method->balancesLightPaths && mapBudget > 0) {
            const uint64_t wanted =
                nL ? nL : static_cast<uint64_t>(cam.width()) * cam.height() * s.samplesPerPhase;
            const uint64_t fit = lightPathsThatFit(wanted, !balance, mapMemory, mapBudget);
            if (fit < wanted) nL = fit, cappedAt = fit;
        }
        return nL;
    };
    // The phases a single process would render before the phase or sample limit.
    uint32_t phaseLimit = std::numeric_limits<uint32_t>::max();
    if (s.phases > 0) phaseLimit = static_cast<uint32_t>(s.phases);
    if (s.spp > 0)
        phaseLimit = std::min<uint32_t>(
            phaseLimit, static_cast<uint32_t>((s.spp + s.samplesPerPhase - 1) / s.samplesPerPhase));

    // Kept from round to round, so that the phase images and the messages reuse their memory:
    // outcomes[r] is rank r's phase of the round at the leader (slot 0: this rank's own).
    std::vector<PhaseOutcome> outcomes(static_cast<size_t>(ranks));
    std::string sent;
    std::vector<std::string> received;
    const int myRank = team ? team->rank() : 0;
    while (true) {
        // ---- the leader plans the round ----
        RoundPlan plan;
        if (leader) {
            plan.stop = !res.stopReason.empty();
            const uint32_t done = static_cast<uint32_t>(res.phases.size());
            if (!plan.stop) {
                uint32_t end = std::min<uint64_t>(uint64_t{done} + ranks, phaseLimit);
                if (planned) {
                    if (done == 0 || planBlockEnd(done - 1) == done)
                        res.blockPlan = {blockLightPaths(), res.integratorState};
                    end = std::min(end, planBlockEnd(done));
                } else {
                    res.blockPlan.lightPaths = blockLightPaths();  // no block: every round
                }
                plan.first = done;
                plan.count = std::max<uint32_t>(1, end - done);
                plan.lightPaths = res.blockPlan.lightPaths;
                plan.carried = res.blockPlan.carried;
            }
        }
        if (team) {
            std::string bytes = leader ? encodeRoundPlan(plan) : std::string();
            team->broadcast(bytes);
            if (!leader) plan = decodeRoundPlan(bytes);
            res.bytesBetweenRanks += bytes.size() * static_cast<uint64_t>(ranks - 1);
        }
        if (plan.stop) break;

        // ---- every rank renders its phase of the round ----
        PhaseOutcome& mine = outcomes[0];
        const bool renders = static_cast<uint32_t>(myRank) < plan.count;
        if (renders) {
            const uint32_t index = plan.first + static_cast<uint32_t>(myRank);
            PhaseContext ctx;
            ctx.seed = s.seed;
            ctx.phase = s.phaseOffset + index * s.phaseStride;
            ctx.index = index;
            ctx.samplesPerPixel = s.samplesPerPhase;
            ctx.maxDepth = s.maxDepth;
            ctx.abort = interrupt ? &interrupt->abort : nullptr;
            ctx.photon = s.photon;
            ctx.photon.lightPathsPerPhase = plan.lightPaths;
            ctx.mapMemoryBytes = std::max(0.0, mapBudget);
            ctx.carried = plan.carried;
            const double start = elapsed();
            mine.stats = integrator->runPhase(scene, ctx, mine.image);
            mine.timeS = elapsed() - start;
        }
        if (team) {
            // The leader keeps its own phase as it is.
            sent.clear();
            if (renders && !leader) encodePhaseOutcome(mine, &sent);
            team->gatherInto(sent, &received);
            if (!leader) continue;
            for (uint32_t r = 1; r < plan.count; ++r) {
                decodePhaseOutcome(received[r], &outcomes[r]);
                res.bytesBetweenRanks += received[r].size();
            }
        }
        ++rounds;

        // ---- the leader takes in the round's phases in order ----
        for (uint32_t r = 0; r < plan.count; ++r) {
            const PhaseOutcome& o = outcomes[r];
            const PhaseImage& phaseImg = o.image;
            const PhaseStats& st = o.stats;
            if (st.aborted) {
                res.stopReason = "interrupted (running phase discarded)";
                break;
            }
            res.film.addPhase(phaseImg);
            if (st.lightPaths > 0) {
                mapMemory.bytesPerLightPath = std::max(
                    1.0, static_cast<double>(st.mapBytes) / static_cast<double>(st.lightPaths));
                mapMemory.measured = true;
            }
            PhaseRecord rec;
            rec.phase = static_cast<int>(res.phases.size() + 1);
            rec.timeS = elapsed();
            rec.phaseTimeS = o.timeS;
            rec.noiseError = res.film.relativeError();
            rec.biasError = res.film.relativeBias();
            rec.estimatedError = std::hypot(rec.noiseError, rec.biasError);
            rec.fractionAboveTarget = s.targetError > 0 ? res.film.fractionAbove(s.targetError) : 0;
            rec.samplesPerPixel = rec.phase * s.samplesPerPhase;
            rec.stats = st;
            if (balance) {
                balance->update(phaseImg, st, res.film);
                if (balance->cameraVariance() > 0 || balance->lightVariance() > 0) {
                    rec.cameraVariance = balance->cameraVariance();
                    rec.lightVariance = balance->lightVariance();
                    rec.optimalLightRatio = balance->optimalRatio();
                }
                res.balanceState = balance->state();
            }
            res.integratorState = integrator->carriedAfter(res.integratorState, st);
            if (s.referenceY)
                compareWithReference(res.film, *s.referenceY, s.referenceStdErr.get(), &rec);
            res.droppedSamples += st.droppedSamples;
            res.truncatedPaths += st.truncatedPaths;
            res.phases.push_back(rec);
            res.totalTimeS = rec.timeS;
            if (onPhase) onPhase(res, s);
            // A limit reached within a round drops the round's later phases: the run is then
            // the one a single process would have rendered.
            res.stopReason = limitReached(rec, r + 1 == plan.count ? rounds : 0);
            if (!res.stopReason.empty()) break;
        }
        if (res.stopReason.empty() && interrupt && interrupt->stop) res.stopReason = "interrupted";
    }
    res.totalTimeS = elapsed();
    if (!leader) return res;
    if (std::string w = errorRiseWarning(res.phases); !w.empty()) res.warnings.push_back(w);
    if (cappedAt > 0)
        res.warnings.push_back("the light paths per phase were held at " +
                               std::to_string(cappedAt) +
                               " or fewer so that the photon maps fit in memory (" +
                               formatGigabytes(mapBudget) + " available to them)");
    if (settings.spp > 0 && settings.spp % s.samplesPerPhase != 0 && !res.phases.empty())
        res.warnings.push_back(
            "render.spp " + std::to_string(settings.spp) + " is not a multiple of " +
            "render.samples_per_phase (" + std::to_string(s.samplesPerPhase) +
            "): whole phases were rendered, " + std::to_string(res.phases.back().samplesPerPixel) +
            " samples per pixel (set samples_per_phase to 1 for exactly " +
            std::to_string(settings.spp) + ")");
    return res;
}

std::string errorRiseWarning(const std::vector<PhaseRecord>& phases) {
    constexpr int kFirst = 8;
    const PhaseRecord* lowest = nullptr;
    for (const PhaseRecord& p : phases)
        if (p.phase >= kFirst && std::isfinite(p.noiseError) &&
            (!lowest || p.noiseError < lowest->noiseError))
            lowest = &p;
    if (!lowest || phases.empty()) return {};
    const PhaseRecord& last = phases.back();
    if (!(last.noiseError > 1.5 * lowest->noiseError)) return {};
    char b[320];
    std::snprintf(b, sizeof b,
                  "the estimated error rose from %.3g %% (phase %d) to %.3g %% (phase %d): rare, "
                  "very bright paths arrived late, so the estimate is heavy-tailed and a shorter "
                  "run would have under-reported its error",
                  100 * lowest->noiseError, lowest->phase, 100 * last.noiseError, last.phase);
    return b;
}

}  // namespace imphoton

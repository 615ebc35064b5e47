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
#include "imphoton/render/light_path_balance.h"
#include "imphoton/render/method_registry.h"
#include "imphoton/render/phase_wire.h"
#include "imphoton/scene/description.h"

namespace imphoton {

namespace {

void compareWithReference(const Film& film, const std::vector<float>& ref,
                          const std::vector<float>* refSe, const std::vector<uint8_t>* region,
                          PhaseRecord* rec) {
    double meanRef = 0;
    size_t n = 0;
    for (size_t i = 0; i < ref.size(); ++i)
        if (film.hasView(i) && ref[i] > 0) meanRef += double{ref[i]}, ++n;
    if (n == 0) return;
    meanRef /= static_cast<double>(n);
    const double eps2 = 1e-4 * meanRef * meanRef;
    double rel = 0, relMse = 0, refNoise = 0, regionRel = 0;
    size_t regionN = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
        if (!film.hasView(i) || !(ref[i] > 0)) continue;
        const double d = film.meanY(i) - double{ref[i]};
        const double norm = double{ref[i]} * double{ref[i]} + eps2;
        rel += std::fabs(d) / double{ref[i]};
        if (region && (*region)[i]) regionRel += std::fabs(d) / double{ref[i]}, ++regionN;
        relMse += d * d / norm;
        if (refSe) refNoise += double{(*refSe)[i]} * double{(*refSe)[i]} / norm;
    }
    rec->referenceError = rel / static_cast<double>(n);
    rec->referenceRelMse = relMse / static_cast<double>(n);
    if (refSe) rec->referenceRelMseExcess = (relMse - refNoise) / static_cast<double>(n);
    if (regionN > 0) rec->referenceRegionError = regionRel / static_cast<double>(regionN);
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

namespace {

// One render: the phase loop of render(), split by what each step decides. The leader (or the
// only process) plans each round, every rank renders its phase of it, and the leader takes the
// round's phases into the film in order and judges the limits after each.
class PhaseLoop {
  public:
    PhaseLoop(const Scene& scene, const RenderSettings& settings, InterruptFlags* interrupt,
              const PhaseCallback& onPhase, const RenderResult* resume);
    RenderResult run();

  private:
    void restore(const RenderResult& resume);
    std::string limitReached(const PhaseRecord& rec, int rounds) const;
    uint64_t blockLightPaths();
    RoundPlan planRound();
    void renderMine(const RoundPlan& plan, bool renders);
    bool takeIn(const RoundPlan& plan);
    PhaseRecord recordPhase(const PhaseOutcome& o);
    void addWarnings();

    const Scene& m_scene;
    const RenderSettings& m_settings;  // as given; m_s with the defaults filled in
    RenderSettings m_s;
    InterruptFlags* m_interrupt;
    const PhaseCallback& m_onPhase;
    MethodChoice m_choice;
    std::unique_ptr<Integrator> m_integrator;
    const ProcessTeam* m_team;
    int m_ranks, m_myRank;
    bool m_leader;
    std::optional<tbb::global_control> m_threads;
    RenderResult m_res;
    std::optional<LightPathBalance> m_balance;
    bool m_planned = false;  // what later phases depend on is renewed per plan block
    Stopwatch m_clock;
    int m_rounds = 0;
    double m_mapBudget = 0;  // what the photon maps may take
    MapMemory m_mapMemory;   // and what they took per light path
    uint64_t m_cappedAt = 0;
    uint32_t m_phaseLimit = std::numeric_limits<uint32_t>::max();
    // Kept from round to round, so that the phase images and the messages reuse their memory:
    // m_outcomes[r] is rank r's phase of the round at the leader (slot 0: this rank's own).
    std::vector<PhaseOutcome> m_outcomes;
    std::string m_sent;
    std::vector<std::string> m_received;
};

// The settings and the reference image checked, then the method chosen.
MethodChoice checkedChoice(const Scene& scene, const RenderSettings& settings) {
    checkRenderSettings(settings);
    if (settings.referenceY &&
        settings.referenceY->size() !=
            static_cast<size_t>(scene.camera().width()) * scene.camera().height())
        throw InputError("reference image: its size differs from the image being rendered");
    if (settings.referenceStdErr &&
        (!settings.referenceY || settings.referenceStdErr->size() != settings.referenceY->size()))
        throw InputError("reference image: its standard errors do not match its luminances");
    if (settings.referenceRegion &&
        (!settings.referenceY || settings.referenceRegion->size() != settings.referenceY->size()))
        throw InputError("reference region: needs a reference image of its size");
    return chooseMethod(settings.method, scene.transport());
}

PhaseLoop::PhaseLoop(const Scene& scene, const RenderSettings& settings, InterruptFlags* interrupt,
                     const PhaseCallback& onPhase, const RenderResult* resume)
    : m_scene(scene),
      m_settings(settings),
      m_s(settings),
      m_interrupt(interrupt),
      m_onPhase(onPhase),
      m_choice(checkedChoice(scene, settings)),
      m_integrator(m_choice.method->make()),
      m_team(settings.team.get()),
      m_ranks(m_team ? m_team->size() : 1),
      m_myRank(m_team ? m_team->rank() : 0),
      m_leader(!m_team || m_team->rank() == 0),
      // A resumed run's clock goes on from the earlier run's time.
      m_clock(resume ? resume->totalTimeS : 0.0),
      m_outcomes(static_cast<size_t>(m_ranks)) {
    if (m_team && resume && !m_leader)
        throw std::logic_error("render: only the leader of a team resumes a run");
    if (settings.threads > 0)
        m_threads.emplace(tbb::global_control::max_allowed_parallelism,
                          static_cast<size_t>(settings.threads));
    const Camera& cam = scene.camera();
    if (m_leader) m_res.film = Film(cam.width(), cam.height(), cam.viewMask());
    // Without any limit a render would never end: fall back to a modest fixed budget.
    if (m_s.timeS <= 0 && m_s.targetError <= 0 && m_s.spp <= 0 && m_s.phases <= 0) m_s.phases = 16;
    // The photon methods' light paths per phase, unless the settings fix them.
    if (m_choice.method->balancesLightPaths && m_s.photon.lightPathsPerPhase == 0)
        m_balance.emplace(static_cast<uint64_t>(cam.width()) * cam.height() * m_s.samplesPerPhase);
    m_planned = m_balance || !m_integrator->initialCarried().empty();
    m_res.integratorState = m_integrator->initialCarried();
    if (resume) restore(*resume);
    m_res.method = std::string(m_choice.method->name);
    m_res.methodReason = m_choice.reason;
    if (scene.transport().polarized) m_res.polarization = scene.transport().polarizedReason;
    m_res.passes = m_choice.method->passes(scene.transport(), m_s.photon);

    m_rounds = static_cast<int>(m_res.phases.size());  // a resumed run's: one phase each
    if (resume && !m_res.phases.empty())
        m_res.stopReason = limitReached(m_res.phases.back(), m_rounds);
    m_mapBudget = m_s.mapMemoryBytes >= 0
                      ? m_s.mapMemoryBytes
                      : 0.8 * physicalMemoryBytes() -
                            kBytesPerPixel * static_cast<double>(cam.width()) * cam.height();
    // The phases a single process would render before the phase or sample limit.
    if (m_s.phases > 0) m_phaseLimit = static_cast<uint32_t>(m_s.phases);
    if (m_s.spp > 0)
        m_phaseLimit = std::min<uint32_t>(
            m_phaseLimit,
            static_cast<uint32_t>((m_s.spp + m_s.samplesPerPhase - 1) / m_s.samplesPerPhase));
}

void PhaseLoop::restore(const RenderResult& resume) {
    const Camera& cam = m_scene.camera();
    if (resume.method != m_choice.method->name)
        throw InputError("resume: the saved run used method " + resume.method + ", not " +
                         std::string(m_choice.method->name));
    if (resume.film.width() != cam.width() || resume.film.height() != cam.height())
        throw InputError("resume: the saved run is " + std::to_string(resume.film.width()) + " x " +
                         std::to_string(resume.film.height()) + " pixels, not " +
                         std::to_string(cam.width()) + " x " + std::to_string(cam.height()));
    if (static_cast<size_t>(resume.film.phases()) != resume.phases.size())
        throw InputError("resume: the saved film and phase records disagree");
    m_res = resume;
    m_res.warnings.clear();
    m_res.stopReason.clear();
    m_res.resumedPhases = static_cast<int>(resume.phases.size());
    if (m_balance)
        m_balance->restore(resume.balanceState);
    else if (!resume.balanceState.empty())
        throw InputError("resume: the saved run balanced its light paths, this one fixes them");
    m_integrator->checkCarried(resume.integratorState);
    if (!m_res.phases.empty()) m_integrator->checkCarried(resume.blockPlan.carried);
}

// Which limit the run has reached after a phase (empty: none), that phase being the last of
// `rounds` rounds so far (a round: the phases the ranks render at once; one phase on one
// process).
std::string PhaseLoop::limitReached(const PhaseRecord& rec, int rounds) const {
    const RenderSettings& s = m_s;
    if (s.targetError > 0 && rec.phase >= s.minPhases && rec.estimatedError <= s.targetError)
        return "target error reached";
    // With a region, both the whole image and the region must be there.
    if (s.referenceTarget > 0 && rec.referenceError <= s.referenceTarget &&
        (!s.referenceRegion || rec.referenceRegionError <= s.referenceTarget))
        return "reference error reached";
    if (s.phases > 0 && rec.phase >= s.phases) return "phase count reached";
    if (s.spp > 0 && rec.samplesPerPixel >= s.spp) return "samples per pixel reached";
    // Do not start a round that would end past the budget.
    if (s.timeS > 0 && rounds > 0 && timeBudgetReached(rec.timeS, rounds, s.timeS))
        return "time budget reached";
    return {};
}

// The light paths of a block's phases (0: the settings').
uint64_t PhaseLoop::blockLightPaths() {
    uint64_t nL = m_balance ? m_balance->next() : m_s.photon.lightPathsPerPhase;
    if (m_choice.method->balancesLightPaths && m_mapBudget > 0) {
        const Camera& cam = m_scene.camera();
        const uint64_t wanted =
            nL ? nL : static_cast<uint64_t>(cam.width()) * cam.height() * m_s.samplesPerPhase;
        const uint64_t fit = lightPathsThatFit(wanted, !m_balance, m_mapMemory, m_mapBudget);
        if (fit < wanted) nL = fit, m_cappedAt = fit;
    }
    return nL;
}

// The leader's plan of the next round, sent to every rank.
RoundPlan PhaseLoop::planRound() {
    RoundPlan plan;
    if (m_leader) {
        plan.stop = !m_res.stopReason.empty();
        const uint32_t done = static_cast<uint32_t>(m_res.phases.size());
        if (!plan.stop) {
            uint32_t end = std::min<uint64_t>(uint64_t{done} + m_ranks, m_phaseLimit);
            if (m_planned) {
                if (done == 0 || planBlockEnd(done - 1) == done)
                    m_res.blockPlan = {blockLightPaths(), m_res.integratorState};
                end = std::min(end, planBlockEnd(done));
            } else {
                m_res.blockPlan.lightPaths = blockLightPaths();  // no block: every round
            }
            plan.first = done;
            plan.count = std::max<uint32_t>(1, end - done);
            plan.lightPaths = m_res.blockPlan.lightPaths;
            plan.carried = m_res.blockPlan.carried;
        }
    }
    if (m_team) {
        std::string bytes = m_leader ? encodeRoundPlan(plan) : std::string();
        m_team->broadcast(bytes);
        if (!m_leader) plan = decodeRoundPlan(bytes);
        m_res.bytesBetweenRanks += bytes.size() * static_cast<uint64_t>(m_ranks - 1);
    }
    return plan;
}

// This rank's phase of the round, into m_outcomes[0]; with a team, the ranks' phases to the
// leader (which keeps its own as it is).
void PhaseLoop::renderMine(const RoundPlan& plan, bool renders) {
    PhaseOutcome& mine = m_outcomes[0];
    if (renders) {
        const uint32_t index = plan.first + static_cast<uint32_t>(m_myRank);
        PhaseContext ctx;
        ctx.seed = m_s.seed;
        ctx.phase = m_s.phaseOffset + index * m_s.phaseStride;
        ctx.index = index;
        ctx.samplesPerPixel = m_s.samplesPerPhase;
        ctx.maxDepth = m_s.maxDepth;
        ctx.abort = m_interrupt ? &m_interrupt->abort : nullptr;
        ctx.photon = m_s.photon;
        ctx.photon.lightPathsPerPhase = plan.lightPaths;
        ctx.mapMemoryBytes = std::max(0.0, m_mapBudget);
        ctx.carried = plan.carried;
        const double start = m_clock.seconds();
        mine.stats = m_integrator->runPhase(m_scene, ctx, mine.image);
        mine.timeS = m_clock.seconds() - start;
    }
    if (!m_team) return;
    m_sent.clear();
    if (renders && !m_leader) encodePhaseOutcome(mine, &m_sent);
    m_team->gatherInto(m_sent, &m_received);
    if (!m_leader) return;
    for (uint32_t r = 1; r < plan.count; ++r) {
        decodePhaseOutcome(m_received[r], &m_outcomes[r]);
        m_res.bytesBetweenRanks += m_received[r].size();
    }
}

// The phase `o` taken into the film, the balance and the carried state: its record.
PhaseRecord PhaseLoop::recordPhase(const PhaseOutcome& o) {
    const PhaseImage& phaseImg = o.image;
    const PhaseStats& st = o.stats;
    m_res.film.addPhase(phaseImg);
    if (st.lightPaths > 0) {
        m_mapMemory.bytesPerLightPath =
            std::max(1.0, static_cast<double>(st.mapBytes) / static_cast<double>(st.lightPaths));
        m_mapMemory.measured = true;
    }
    PhaseRecord rec;
    rec.phase = static_cast<int>(m_res.phases.size() + 1);
    rec.timeS = m_clock.seconds();
    rec.phaseTimeS = o.timeS;
    rec.noiseError = m_res.film.relativeError();
    rec.biasError = m_res.film.relativeBias();
    rec.estimatedError = std::hypot(rec.noiseError, rec.biasError);
    rec.fractionAboveTarget = m_s.targetError > 0 ? m_res.film.fractionAbove(m_s.targetError) : 0;
    rec.samplesPerPixel = rec.phase * m_s.samplesPerPhase;
    rec.stats = st;
    if (m_balance) {
        m_balance->update(phaseImg, st, m_res.film);
        if (m_balance->cameraVariance() > 0 || m_balance->lightVariance() > 0) {
            rec.cameraVariance = m_balance->cameraVariance();
            rec.lightVariance = m_balance->lightVariance();
            rec.optimalLightRatio = m_balance->optimalRatio();
        }
        m_res.balanceState = m_balance->state();
    }
    m_res.integratorState = m_integrator->carriedAfter(m_res.integratorState, st);
    if (m_s.referenceY)
        compareWithReference(m_res.film, *m_s.referenceY, m_s.referenceStdErr.get(),
                             m_s.referenceRegion.get(), &rec);
    m_res.droppedSamples += st.droppedSamples;
    m_res.truncatedPaths += st.truncatedPaths;
    return rec;
}

// The leader takes in the round's phases in order; false once a limit is reached.
bool PhaseLoop::takeIn(const RoundPlan& plan) {
    for (uint32_t r = 0; r < plan.count; ++r) {
        if (m_outcomes[r].stats.aborted) {
            m_res.stopReason = "interrupted (running phase discarded)";
            return false;
        }
        const PhaseRecord rec = recordPhase(m_outcomes[r]);
        m_res.phases.push_back(rec);
        m_res.totalTimeS = rec.timeS;
        if (m_onPhase) m_onPhase(m_res, m_s);
        // A limit reached within a round drops the round's later phases: the run is then the
        // one a single process would have rendered.
        m_res.stopReason = limitReached(rec, r + 1 == plan.count ? m_rounds : 0);
        if (!m_res.stopReason.empty()) return false;
    }
    return true;
}

void PhaseLoop::addWarnings() {
    if (std::string w = errorRiseWarning(m_res.phases); !w.empty()) m_res.warnings.push_back(w);
    if (m_cappedAt > 0)
        m_res.warnings.push_back("the light paths per phase were held at " +
                                 std::to_string(m_cappedAt) +
                                 " or fewer so that the photon maps fit in memory (" +
                                 formatGigabytes(m_mapBudget) + " available to them)");
    const int spp = m_settings.spp;
    if (spp > 0 && spp % m_s.samplesPerPhase != 0 && !m_res.phases.empty())
        m_res.warnings.push_back("render.spp " + std::to_string(spp) + " is not a multiple of " +
                                 "render.samples_per_phase (" +
                                 std::to_string(m_s.samplesPerPhase) +
                                 "): whole phases were rendered, " +
                                 std::to_string(m_res.phases.back().samplesPerPixel) +
                                 " samples per pixel (set samples_per_phase to 1 for exactly " +
                                 std::to_string(spp) + ")");
}

RenderResult PhaseLoop::run() {
    while (true) {
        const RoundPlan plan = planRound();
        if (plan.stop) break;
        renderMine(plan, static_cast<uint32_t>(m_myRank) < plan.count);
        if (!m_leader) continue;
        ++m_rounds;
        if (takeIn(plan) && m_interrupt && m_interrupt->stop) m_res.stopReason = "interrupted";
    }
    m_res.totalTimeS = m_clock.seconds();
    if (m_leader) addWarnings();
    return std::move(m_res);
}

}  // namespace

RenderResult render(const Scene& scene, const RenderSettings& settings, InterruptFlags* interrupt,
                    const PhaseCallback& onPhase, const RenderResult* resume) {
    return PhaseLoop(scene, settings, interrupt, onPhase, resume).run();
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

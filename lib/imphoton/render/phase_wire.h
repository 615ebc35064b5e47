#pragma once
// What the ranks of a PhaseTeam (render/phase_team.h) send each other, as bytes: the
// leader's plan of a round, and each rendered phase back to the leader. Ranks are copies of
// one binary on one kind of machine (as MPI jobs are), so numbers travel as their bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "imphoton/integrators/integrator.h"

namespace imphoton {

/// The phases of one round: first .. first + count - 1, rank r renders first + r.
struct RoundPlan {
    bool stop = false;  ///< no more rounds: the run has ended
    uint32_t first = 0, count = 0;
    uint64_t lightPaths = 0;  ///< pm, cpim: light paths of each (0: the settings')
    std::vector<int64_t> carried;
};

/// A rendered phase on its way to the leader.
struct PhaseOutcome {
    PhaseStats stats;
    double timeS = 0;  ///< the phase's own wall time on its rank
    PhaseImage image;
};

std::string encodeRoundPlan(const RoundPlan& p);
RoundPlan decodeRoundPlan(const std::string& bytes);
std::string encodePhaseOutcome(const PhaseOutcome& o);
PhaseOutcome decodePhaseOutcome(const std::string& bytes);

}  // namespace imphoton

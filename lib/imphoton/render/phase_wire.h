#pragma once
// A render shared by the ranks of a ProcessTeam (core/process_team.h). Before each round
// the leader hands every rank the round's plan (which phases, their light paths and carried
// state); each rank renders its phase of the round; the leader receives the phase images,
// adds them to the film in phase order and decides after every phase whether a limit is
// reached. So the film is the one a single process makes of the same phases, bit for bit,
// whatever the number of ranks. This file: those messages as bytes. Ranks are copies of one
// binary on one kind of machine (as MPI jobs are), so numbers travel as their bytes.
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
/// Appends to `into`, and reads into `o`, reusing their memory (a phase image is megabytes,
/// and sent every round).
void encodePhaseOutcome(const PhaseOutcome& o, std::string* into);
void decodePhaseOutcome(const std::string& bytes, PhaseOutcome* o);

}  // namespace imphoton

#pragma once
// Processes that render the phases of one run together: the command line under MPI, one
// process per rank (apps/imphoton/mpi_session.h). The library itself needs no MPI.
//
// Rank 0 leads. Before each round it hands every rank the round's plan (which phases, their
// light paths and carried state: render/phase_wire.h); each rank renders its phase of the
// round; the leader receives the phase images, adds them to the film in phase order and
// decides, after every phase, whether a limit is reached. So the film is the one a single
// process would have made of the same phases, bit for bit, whatever the number of ranks.
#include <string>
#include <vector>

namespace imphoton {

class PhaseTeam {
  public:
    virtual ~PhaseTeam() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    /// The leader's bytes to every rank (replaced at the others).
    virtual void broadcast(std::string& bytes) const = 0;
    /// Every rank's bytes at the leader, in rank order; the others get an empty list.
    virtual std::vector<std::string> gather(const std::string& mine) const = 0;
};

}  // namespace imphoton

#pragma once
// Processes that share the conditions of a study (the command line under MPI, one process
// per rank: apps/imphoton/mpi_session.h). The library needs no MPI.
//
// The conditions are handed out one at a time, the largest first, to whichever rank asks:
// a rank asks when it has finished one (handing in its result) and gets the next. The
// leader (rank 0) renders conditions too and answers the others between its phases, so a
// rank waits at most about one phase for its next condition. The leader writes summary.json
// and report.html, in condition order, after every result.
#include <functional>
#include <string>
#include <vector>

namespace imphoton::study {

class ConditionTeam {
  public:
    virtual ~ConditionTeam() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    /// A rank other than the leader: hands in the condition it finished (done < 0: none yet)
    /// with its result as bytes, and returns the next condition to do (< 0: none left).
    virtual long handIn(long done, const std::string& result) const = 0;

    /// What one rank handed in, and whether the leader's answer released it (nothing left).
    struct Delivery {
        int rank = 0;
        long done = -1;
        std::string result;
        bool released = false;
    };
    /// The leader: answers every rank that has asked, giving it next() (< 0 releases it); with
    /// `wait`, first waits until one has.
    virtual std::vector<Delivery> serve(const std::function<long()>& next, bool wait) const = 0;
};

}  // namespace imphoton::study

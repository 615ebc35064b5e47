#pragma once
// Processes that share one run — the phases of a render (render/renderer.h), the conditions
// of a study, the sun directions or moments of a sun-load — on the command line under MPI,
// one process per rank (apps/imphoton/mpi_session.h). The library needs no MPI. Rank 0 leads.
//
// Collective steps (every rank calls them together): the leader's bytes to all (broadcast),
// everyone's bytes to the leader (gather). Shared lists of independent items (shareWork):
// the items are handed out one at a time, in the order given (the largest first), to
// whichever rank asks: a rank asks when it has finished one, handing in its result, and gets
// the next. The first items go to the other ranks (the leader waits for their first
// request); then the leader (rank 0) works on items too and answers the others whenever its
// work lets it (between render phases: ProcessTeam::serve), so a rank waits at most about that
// long.
#include <functional>
#include <string>
#include <vector>

namespace imphoton {

class ProcessTeam {
  public:
    virtual ~ProcessTeam() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;
    /// The leader's bytes to every rank (replaced at the others).
    virtual void broadcast(std::string& bytes) const = 0;
    /// Every rank's bytes at the leader, in rank order; the others get an empty list.
    std::vector<std::string> gather(const std::string& mine) const {
        std::vector<std::string> all;
        gatherInto(mine, &all);
        return all;
    }
    /// The same into `all`, whose strings keep their memory from call to call.
    virtual void gatherInto(const std::string& mine, std::vector<std::string>* all) const = 0;

    /// A rank other than the leader: hands in the item it finished (done < 0: none) with its
    /// result as bytes, and returns the next item to do (< 0: none left).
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

/// Items `order` shared by the ranks of `team`. On every rank work(i, serve) does item i and
/// returns its result (bytes), calling serve() now and then (the leader answers the others
/// there; elsewhere it does nothing); take(i, rank, result) receives, at the leader alone,
/// each result as it arrives, the leader's own too. `stop()` true: no more items are handed
/// out (the running ones finish). Returns when every rank has been released.
void shareWork(const ProcessTeam& team, const std::vector<long>& order,
               const std::function<std::string(long, const std::function<void()>&)>& work,
               const std::function<void(long, int, const std::string&)>& take,
               const std::function<bool()>& stop = {});

}  // namespace imphoton

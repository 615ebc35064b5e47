#pragma once
// MPI for the command line. Optional at build time (IMPHOTON_HAVE_MPI, when CMake finds MPI)
// and used only when the process was started by an MPI launcher (mpirun, mpiexec, srun): a
// process started on its own never initialises MPI and runs exactly as a build without it.
#include <string>
#include <vector>

#include "imphoton/core/process_team.h"

namespace imphoton::cli {

/// Also the team of processes that share a run (core/process_team.h).
class MpiSession final : public ProcessTeam {
  public:
    /// Initialises MPI when launched by an MPI launcher (and the build has MPI).
    MpiSession(int* argc, char*** argv);
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;

    /// The session of this process (one, made by main).
    static const MpiSession& current();

    int rank() const override { return m_rank; }
    int size() const override { return m_size; }
    bool distributed() const { return m_size > 1; }
    bool leader() const { return m_rank == 0; }
    void gatherInto(const std::string& mine, std::vector<std::string>* all) const override;
    /// Rank 0's string to every rank.
    void broadcast(std::string& bytes) const override;
    long handIn(long done, const std::string& result) const override;
    std::vector<Delivery> serve(const std::function<long()>& next, bool wait) const override;
    /// Ends every rank with `code` (a rank failed: its message is already printed).
    [[noreturn]] void abortAll(int code) const;

  private:
    int m_rank = 0, m_size = 1;
    bool m_initialised = false;
};

}  // namespace imphoton::cli

#include "mpi_session.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>

#ifdef IMPHOTON_HAVE_MPI
// The C API only: Open MPI's and MPICH's old C++ bindings would need their C++ library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace imphoton::cli {
namespace {

const MpiSession* g_session = nullptr;

/// Set by Open MPI's mpirun, MPICH's Hydra and PMIx launchers (Slurm's srun among them).
bool launchedByMpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

}  // namespace

MpiSession::MpiSession(int* argc, char*** argv) {
    g_session = this;
#ifdef IMPHOTON_HAVE_MPI
    if (!launchedByMpi()) return;
    MPI_Init(argc, argv);
    m_initialised = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
    MPI_Comm_size(MPI_COMM_WORLD, &m_size);
#else
    (void)argc, (void)argv;
#endif
}

MpiSession::~MpiSession() {
#ifdef IMPHOTON_HAVE_MPI
    if (m_initialised) MPI_Finalize();
#endif
    g_session = nullptr;
}

const MpiSession& MpiSession::current() {
    if (!g_session) throw std::logic_error("MpiSession::current: no session (main makes it)");
    return *g_session;
}

#ifdef IMPHOTON_HAVE_MPI
namespace {
// MPI counts are ints: long messages (a phase image of a large picture) go in pieces.
constexpr size_t kPiece = size_t{1} << 30;
}  // namespace
#endif

std::vector<std::string> MpiSession::gather(const std::string& mine) const {
    if (!distributed()) return {mine};
    std::vector<std::string> out;
#ifdef IMPHOTON_HAVE_MPI
    constexpr int kTag = 17;
    if (m_rank != 0) {
        uint64_t len = mine.size();
        MPI_Send(&len, 1, MPI_UINT64_T, 0, kTag, MPI_COMM_WORLD);
        for (size_t at = 0; at < mine.size(); at += kPiece)
            MPI_Send(mine.data() + at, static_cast<int>(std::min(kPiece, mine.size() - at)),
                     MPI_CHAR, 0, kTag, MPI_COMM_WORLD);
        return out;
    }
    out.push_back(mine);
    for (int r = 1; r < m_size; ++r) {
        uint64_t len = 0;
        MPI_Recv(&len, 1, MPI_UINT64_T, r, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::string bytes(static_cast<size_t>(len), '\0');
        for (size_t at = 0; at < bytes.size(); at += kPiece)
            MPI_Recv(bytes.data() + at, static_cast<int>(std::min(kPiece, bytes.size() - at)),
                     MPI_CHAR, r, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        out.push_back(std::move(bytes));
    }
#endif
    return out;
}

void MpiSession::broadcast(std::string& bytes) const {
    if (!distributed()) return;
#ifdef IMPHOTON_HAVE_MPI
    uint64_t len = bytes.size();
    MPI_Bcast(&len, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    bytes.resize(static_cast<size_t>(len));
    for (size_t at = 0; at < bytes.size(); at += kPiece)
        MPI_Bcast(bytes.data() + at, static_cast<int>(std::min(kPiece, bytes.size() - at)),
                  MPI_CHAR, 0, MPI_COMM_WORLD);
#endif
}

void MpiSession::abortAll(int code) const {
#ifdef IMPHOTON_HAVE_MPI
    if (m_initialised) MPI_Abort(MPI_COMM_WORLD, code);
#endif
    std::exit(code);
}

}  // namespace imphoton::cli

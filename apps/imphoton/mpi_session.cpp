#include "mpi_session.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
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
    if (launchedByMpi())
        std::fprintf(stderr,
                     "imphoton: warning: started by an MPI launcher, but this build has no MPI "
                     "(built with -DIMPHOTON_MPI=OFF or without libopenmpi-dev): every process "
                     "runs the whole command on its own\n");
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
constexpr int kGatherTag = 17, kHandInTag = 21, kAnswerTag = 23;

void sendBytes(const std::string& bytes, int to, int tag) {
    const uint64_t len = bytes.size();
    MPI_Send(&len, 1, MPI_UINT64_T, to, tag, MPI_COMM_WORLD);
    for (size_t at = 0; at < bytes.size(); at += kPiece)
        MPI_Send(bytes.data() + at, static_cast<int>(std::min(kPiece, bytes.size() - at)), MPI_CHAR,
                 to, tag, MPI_COMM_WORLD);
}

// Into `bytes`, which keeps its memory (resize within the capacity touches no new pages).
void receiveBytes(int from, int tag, std::string* bytes) {
    uint64_t len = 0;
    MPI_Recv(&len, 1, MPI_UINT64_T, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    bytes->resize(static_cast<size_t>(len));
    for (size_t at = 0; at < bytes->size(); at += kPiece)
        MPI_Recv(bytes->data() + at, static_cast<int>(std::min(kPiece, bytes->size() - at)),
                 MPI_CHAR, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}
}  // namespace
#endif

void MpiSession::gatherInto(const std::string& mine, std::vector<std::string>* all) const {
    if (!distributed()) {
        all->assign(1, mine);
        return;
    }
#ifdef IMPHOTON_HAVE_MPI
    if (m_rank != 0) {
        all->clear();
        sendBytes(mine, 0, kGatherTag);
        return;
    }
    all->resize(static_cast<size_t>(m_size));
    (*all)[0] = mine;
    for (int r = 1; r < m_size; ++r) receiveBytes(r, kGatherTag, &(*all)[r]);
#endif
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
#else
    (void)bytes;
#endif
}

long MpiSession::handIn(long done, const std::string& result) const {
    int64_t next = -1;
#ifdef IMPHOTON_HAVE_MPI
    const int64_t d = done;
    MPI_Send(&d, 1, MPI_INT64_T, 0, kHandInTag, MPI_COMM_WORLD);
    sendBytes(result, 0, kHandInTag);
    MPI_Recv(&next, 1, MPI_INT64_T, 0, kAnswerTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
#else
    (void)done, (void)result;
#endif
    return static_cast<long>(next);
}

std::vector<ProcessTeam::Delivery> MpiSession::serve(const std::function<long()>& next,
                                                     bool wait) const {
    std::vector<Delivery> out;
#ifdef IMPHOTON_HAVE_MPI
    while (true) {
        MPI_Status status;
        int asked = 0;
        MPI_Iprobe(MPI_ANY_SOURCE, kHandInTag, MPI_COMM_WORLD, &asked, &status);
        if (!asked) {
            if (!wait || !out.empty()) break;
            MPI_Probe(MPI_ANY_SOURCE, kHandInTag, MPI_COMM_WORLD, &status);
        }
        Delivery d;
        d.rank = status.MPI_SOURCE;
        int64_t done = -1;
        MPI_Recv(&done, 1, MPI_INT64_T, d.rank, kHandInTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        d.done = static_cast<long>(done);
        receiveBytes(d.rank, kHandInTag, &d.result);
        const int64_t answer = next();
        d.released = answer < 0;
        MPI_Send(&answer, 1, MPI_INT64_T, d.rank, kAnswerTag, MPI_COMM_WORLD);
        out.push_back(std::move(d));
    }
#else
    (void)next, (void)wait;
#endif
    return out;
}

void MpiSession::abortAll(int code) const {
#ifdef IMPHOTON_HAVE_MPI
    if (m_initialised) MPI_Abort(MPI_COMM_WORLD, code);
#endif
    std::exit(code);
}

}  // namespace imphoton::cli

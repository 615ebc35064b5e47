#include "imphoton/core/process_team.h"

namespace imphoton {

void shareWork(const ProcessTeam& team, const std::vector<long>& order,
               const std::function<std::string(long, const std::function<void()>&)>& work,
               const std::function<void(long, int, const std::string&)>& take,
               const std::function<bool()>& stop) {
    const auto nothing = [] {};
    if (team.rank() != 0) {
        long done = -1;
        std::string result;
        for (long i; (i = team.handIn(done, result)) >= 0;) {
            result = work(i, nothing);
            done = i;
        }
        return;
    }
    size_t handedOut = 0;
    const auto next = [&]() -> long {
        if ((stop && stop()) || handedOut == order.size()) return -1;
        return order[handedOut++];
    };
    int released = 0;
    // Answers the ranks that asked; returns how many did.
    const auto answer = [&](bool wait) {
        const std::vector<ProcessTeam::Delivery> ds = team.serve(next, wait);
        for (const ProcessTeam::Delivery& d : ds) {
            if (d.done >= 0) take(d.done, d.rank, d.result);
            released += d.released ? 1 : 0;
        }
        return static_cast<int>(ds.size());
    };
    const std::function<void()> serveNow = [&] { answer(false); };
    // Every other rank asks as soon as it starts (handing in nothing): the first items go to
    // them before the leader takes one, so none waits for the leader's first pause.
    for (int asked = 0; asked < team.size() - 1;) asked += answer(true);
    for (long i; (i = next()) >= 0;) {
        std::string r = work(i, serveNow);
        take(i, 0, r);
        answer(false);
    }
    while (released < team.size() - 1) answer(true);
}

}  // namespace imphoton

#include "interrupt.h"

#include <unistd.h>

#include <csignal>

namespace imphoton::cli {

namespace {

InterruptFlags* g_interrupt = nullptr;
volatile std::sig_atomic_t g_sigints = 0;

extern "C" void onSigint(int) {
    g_sigints = g_sigints + 1;
    if (!g_interrupt) return;
    if (g_sigints == 1) {
        g_interrupt->stop = true;
        const char msg[] =
            "\nimphoton: interrupt: finishing this phase, then writing (Ctrl-C again to stop "
            "now)\n";
        [[maybe_unused]] auto n = write(2, msg, sizeof msg - 1);
    } else if (g_sigints == 2) {
        g_interrupt->stop = true;
        g_interrupt->abort = true;
    } else {
        std::signal(SIGINT, SIG_DFL);
        std::raise(SIGINT);
    }
}

}  // namespace

InterruptGuard::InterruptGuard(InterruptFlags* flags) {
    g_interrupt = flags;
    g_sigints = 0;
    std::signal(SIGINT, onSigint);
    std::signal(SIGTERM, onSigint);
}

InterruptGuard::~InterruptGuard() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    g_interrupt = nullptr;
}

}  // namespace imphoton::cli

#pragma once
// Ctrl-C and SIGTERM for long runs: the first finishes the running phase, then the command
// writes what it has; the second also drops the running phase; the third terminates.
#include "imphoton/render/renderer.h"

namespace imphoton::cli {

/// Routes SIGINT/SIGTERM to `flags` until the guard is destroyed.
class InterruptGuard {
  public:
    explicit InterruptGuard(InterruptFlags* flags);
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

}  // namespace imphoton::cli

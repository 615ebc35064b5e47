#pragma once
// The progress line on stderr: phase, elapsed time, estimated error, ETA. On a terminal it
// redraws one line; otherwise it prints a line at most every few seconds (CI logs).
#include <chrono>

#include "imphoton/render/renderer.h"

namespace imphoton::cli {

class Progress {
  public:
    explicit Progress(bool enabled);
    void update(const RenderResult& r, const RenderSettings& s);
    void finish();

  private:
    bool m_enabled, m_tty;
    std::chrono::steady_clock::time_point m_lastPrint{};
    bool m_printed = false;
};

}  // namespace imphoton::cli

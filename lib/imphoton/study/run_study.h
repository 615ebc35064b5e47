#pragma once
// Runs a HUD study: for each condition the driver's view (EXR, false-colour PNG, convergence
// log), a fisheye from the eye for glare, and the HUD metrics; summary.json and report.html
// are rewritten after every condition, so an interrupted study keeps what it did, and each
// finished condition leaves its result file, from which a resumed study goes on. Called by
// `imphoton study` and by the VTK layer (vtkImphotonStudy, and so from Python).
#include <functional>
#include <string>
#include <vector>

#include "imphoton/core/process_team.h"
#include "imphoton/render/render_overrides.h"
#include "imphoton/scenefile/scene_file.h"
#include "imphoton/study/study_report.h"

namespace imphoton::study {

struct StudyRunOptions {
    std::string outputDir;
    /// Render time per condition in seconds, view and fisheye together; <= 0: the study's.
    double timeS = -1;
    /// > 0: the view and the fisheye render this many phases each instead of a time, so that
    /// the numbers do not depend on the machine (a reproducible study).
    int phases = 0;
    /// Processes sharing the conditions (core/process_team.h); null: this one alone. Only the
    /// leader's StudyRun holds the results.
    const ProcessTeam* team = nullptr;
    /// Method, seed and threads over the scene's (the stopping rule is the study's time).
    RenderOverrides render;
    scenefile::MeshLoader meshLoader;
    InterruptFlags* interrupt = nullptr;
    /// Keep the conditions an earlier run of the same study and settings finished in this
    /// folder (their NN-name.result.json, study/condition_result.h) and render only the rest.
    bool resume = false;
    /// Progress: a line per condition ("[1/8] day, LED 10000 — sun zenith ...") and one per
    /// result (its findings); after every phase of a view render; at the end of one.
    std::function<void(const std::string&)> onMessage;
    PhaseCallback onPhase;
    std::function<void()> onRenderEnd;
    /// After every phase of every render, the fisheye's too, and between the longer steps of
    /// measuring and writing a condition (where the leader of a shared study answers the other
    /// ranks).
    std::function<void()> onAnyPhase;
};

struct StudyRun {
    Study study;
    std::vector<StudyResult> results;  ///< fewer than the conditions when interrupted
    size_t resumedConditions = 0;      ///< of results, kept from an earlier run (resume)
    std::string summaryPath, reportPath;
};

/// Throws InputError for a bad study file or condition (naming the file and the key).
StudyRun runStudy(const std::string& studyPath, const StudyRunOptions& options);

}  // namespace imphoton::study

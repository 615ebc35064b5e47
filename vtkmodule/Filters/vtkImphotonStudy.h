/**
 * @class vtkImphotonStudy
 * @brief Runs a HUD study file (the same as `imphoton study`) and outputs its results.
 *
 * A source with one vtkTable output: one row per condition rendered, with the columns Name,
 * Method, Environment (strings) and LedLuminance, BlackLevel (cd/m², fraction), Time (s),
 * EstimatedError, DGP, EyeIlluminance (lx), BackgroundLuminance, SymbolLuminance,
 * SpotLuminance, VeilingLuminance (cd/m²), SymbolContrastRatio, SymbolVisibilityLevel,
 * SpotVisibilityLevel, SymbolPasses, SpotNoticed (0/1), SunVisibleFraction, SunAngleFromView
 * (degrees, NaN without a solar position), SunEyeIlluminance (lx), SunReflexLuminance
 * (cd/m²). Field data: "SummaryPath" and
 * "ReportPath", the files written to OutputDirectory (per condition also its EXR, false-colour
 * PNG, fisheye EXR and convergence log, as the command line writes them).
 *
 * A bad study file is an error (vtkErrorMacro, naming the file and the key) and an empty
 * table. AbortExecute ends the study after the running phase, keeping what it did.
 */
#ifndef vtkImphotonStudy_h
#define vtkImphotonStudy_h

#include "ImphotonFiltersModule.h"
#include "vtkTableAlgorithm.h"

class IMPHOTONFILTERS_EXPORT vtkImphotonStudy : public vtkTableAlgorithm {
  public:
    static vtkImphotonStudy* New();
    vtkTypeMacro(vtkImphotonStudy, vtkTableAlgorithm);
    void PrintSelf(ostream& os, vtkIndent indent) override;

    ///@{
    /// The study file (JSON: a base scene with a "hud" block and its conditions) and the
    /// folder its outputs go to (created if missing). Both required.
    vtkSetStringMacro(StudyFileName);
    vtkGetStringMacro(StudyFileName);
    vtkSetStringMacro(OutputDirectory);
    vtkGetStringMacro(OutputDirectory);
    ///@}

    ///@{
    /// Render time per condition in seconds, view and fisheye together; 0 or negative
    /// (default): the study's "time".
    vtkSetMacro(TimeBudget, double);
    vtkGetMacro(TimeBudget, double);
    /// "auto", "pt", "pm" or "cpim"; empty (default): the scene's.
    vtkSetStringMacro(Method);
    vtkGetStringMacro(Method);
    /// Random seed; negative (default): the scene's.
    vtkSetMacro(Seed, int);
    vtkGetMacro(Seed, int);
    /// Threads; 0 (default): all cores.
    vtkSetClampMacro(Threads, int, 0, 1024);
    vtkGetMacro(Threads, int);
    ///@}

  protected:
    vtkImphotonStudy();
    ~vtkImphotonStudy() override;
    int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

    char* StudyFileName = nullptr;
    char* OutputDirectory = nullptr;
    double TimeBudget = -1;
    char* Method = nullptr;
    int Seed = -1;
    int Threads = 0;

  private:
    vtkImphotonStudy(const vtkImphotonStudy&) = delete;
    void operator=(const vtkImphotonStudy&) = delete;
};

#endif

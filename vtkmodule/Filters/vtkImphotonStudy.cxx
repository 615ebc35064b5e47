#include "vtkImphotonStudy.h"

#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <limits>
#include <string>
#include <vector>

#include "imphoton/core/error.h"
#include "imphoton/study/run_study.h"
#include "meshio/vtk_mesh_reader.h"
#include "table_output.h"

using namespace imphoton;

vtkStandardNewMacro(vtkImphotonStudy);

vtkImphotonStudy::vtkImphotonStudy() {
    this->SetNumberOfInputPorts(0);
}

vtkImphotonStudy::~vtkImphotonStudy() {
    this->SetStudyFileName(nullptr);
    this->SetOutputDirectory(nullptr);
    this->SetMethod(nullptr);
}

namespace {

void addStrings(vtkTable* t, const char* name, const std::vector<std::string>& values) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    for (const std::string& v : values) a->InsertNextValue(v);
    t->AddColumn(a);
}

void addField(vtkTable* t, const char* name, const std::string& value) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    t->GetFieldData()->AddArray(a);
}

// The study's results as columns, one row per condition.
void fillTable(const study::StudyRun& run, vtkTable* out) {
    std::vector<std::string> names, methods, environments;
    std::vector<double> led, black, time, error, dgp, ev, bg, symbol, spot, veil, cr, symbolVl,
        spotVl, passes, noticed, sunOpen, sunAngle, sunEye, sunReflex;
    constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    for (const study::StudyResult& r : run.results) {
        const hud::HudMetrics& m = r.metrics;
        names.push_back(r.name);
        methods.push_back(r.method);
        environments.push_back(r.environment);
        led.push_back(r.ledLuminance);
        black.push_back(r.blackLevel);
        time.push_back(r.timeS);
        error.push_back(r.estimatedError);
        dgp.push_back(r.dgp);
        ev.push_back(r.evLx);
        bg.push_back(m.background.mean);
        symbol.push_back(m.symbol.mean);
        spot.push_back(m.spot.mean);
        veil.push_back(m.veilingCdM2);
        cr.push_back(m.symbolContrastRatio.value_or(kNone));
        symbolVl.push_back(m.symbolVl);
        spotVl.push_back(m.spotVl);
        passes.push_back(m.symbolPasses ? 1 : 0);
        noticed.push_back(m.spotNoticed ? 1 : 0);
        sunOpen.push_back(r.sunVisibleFraction);
        sunAngle.push_back(r.sunAngleFromViewDeg.value_or(kNone));
        sunEye.push_back(r.sunEyeIlluminanceLx);
        sunReflex.push_back(r.sunReflexCdM2);
    }
    addStrings(out, "Name", names);
    addStrings(out, "Method", methods);
    addStrings(out, "Environment", environments);
    vtkfilters::TableColumns c(out);
    c.add("LedLuminance", led);
    c.add("BlackLevel", black);
    c.add("Time", time);
    c.add("EstimatedError", error);
    c.add("DGP", dgp);
    c.add("EyeIlluminance", ev);
    c.add("BackgroundLuminance", bg);
    c.add("SymbolLuminance", symbol);
    c.add("SpotLuminance", spot);
    c.add("VeilingLuminance", veil);
    c.add("SymbolContrastRatio", cr);
    c.add("SymbolVisibilityLevel", symbolVl);
    c.add("SpotVisibilityLevel", spotVl);
    c.add("SymbolPasses", passes);
    c.add("SpotNoticed", noticed);
    c.add("SunVisibleFraction", sunOpen);
    c.add("SunAngleFromView", sunAngle);
    c.add("SunEyeIlluminance", sunEye);
    c.add("SunReflexLuminance", sunReflex);
    addField(out, "SummaryPath", run.summaryPath);
    addField(out, "ReportPath", run.reportPath);
}

}  // namespace

int vtkImphotonStudy::RequestData(vtkInformation*, vtkInformationVector**,
                                  vtkInformationVector* outputVector) {
    vtkTable* out = vtkTable::GetData(outputVector);
    out->Initialize();
    const std::string who = "vtkImphotonStudy: ";
    try {
        if (!this->StudyFileName || !*this->StudyFileName)
            throw InputError(who + "StudyFileName: not set");
        if (!this->OutputDirectory || !*this->OutputDirectory)
            throw InputError(who + "OutputDirectory: not set");
        InterruptFlags flags;
        study::StudyRunOptions opt;
        opt.outputDir = this->OutputDirectory;
        opt.timeS = this->TimeBudget;
        opt.render.method = this->Method ? this->Method : "";
        opt.render.seed = this->Seed;
        opt.render.threads = this->Threads;
        opt.meshLoader = [](const std::string& path) { return vtkio::readMesh(path); };
        opt.interrupt = &flags;
        opt.onPhase = [&](const RenderResult&, const RenderSettings&) {
            if (this->GetAbortExecute()) flags.stop = true;
        };
        fillTable(study::runStudy(this->StudyFileName, opt), out);
    } catch (const std::exception& ex) {
        out->Initialize();
        vtkErrorMacro(<< ex.what());
        this->SetErrorCode(vtkErrorCode::UserError);
    }
    return 1;
}

void vtkImphotonStudy::PrintSelf(ostream& os, vtkIndent indent) {
    this->Superclass::PrintSelf(os, indent);
    auto s = [](const char* v) { return v ? v : "(none)"; };
    os << indent << "StudyFileName: " << s(this->StudyFileName) << "\n";
    os << indent << "OutputDirectory: " << s(this->OutputDirectory) << "\n";
    os << indent << "TimeBudget: " << this->TimeBudget << "\n";
    os << indent << "Method: " << s(this->Method) << "\n";
    os << indent << "Seed: " << this->Seed << "\n";
    os << indent << "Threads: " << this->Threads << "\n";
}

#include "vtkImphotonRenderer.h"

#include <vtkCamera.h>
#include <vtkCommunicator.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "environment_fields.h"
#include "imphoton/core/error.h"
#include "imphoton/hud/hud_regions.h"
#include "imphoton/io/convergence_log.h"
#include "imphoton/render/renderer.h"
#include "imphoton/scene/scene.h"
#include "scene_assembly.h"

using namespace imphoton;

vtkStandardNewMacro(vtkImphotonRenderer);
vtkCxxSetObjectMacro(vtkImphotonRenderer, Camera, vtkCamera);

struct vtkImphotonRenderer::Internals {
    std::vector<std::array<double, 4>> pointLights;
};

namespace {

// This rank's share of a render split over `ranks` processes: the phases rank, rank + P, ...
// of one render with the requested totals. Returns false when the rank has no phase at all.
bool shareOfPhases(RenderSettings& s, int rank, int ranks) {
    if (ranks <= 1) return true;
    if (s.spp > 0) {
        const int total = (s.spp + s.samplesPerPhase - 1) / s.samplesPerPhase;
        s.phases = s.phases > 0 ? std::min(s.phases, total) : total;
        s.spp = 0;
    }
    if (s.phases > 0) {
        if (rank >= s.phases) return false;
        s.phases = (s.phases - rank + ranks - 1) / ranks;
    }
    // Each rank's film holds 1/P of the phases: its error is sqrt(P) times the merged one.
    if (s.targetError > 0) s.targetError *= std::sqrt(static_cast<double>(ranks));
    s.minPhases = std::max(2, (s.minPhases + ranks - 1) / ranks);
    s.phaseOffset = static_cast<uint32_t>(rank);
    s.phaseStride = static_cast<uint32_t>(ranks);
    return true;
}

// Films travel as [phases, has bias, sum RGB (3n), mean Y (n), M2 Y (n), mean bias (n),
// block mean bias (b), block M2 bias (b)], the bias parts zero without bias estimates, so that
// every rank's array has the same size.
void packFilm(const Film& f, vtkDoubleArray* a) {
    const size_t n = static_cast<size_t>(f.width()) * f.height(), b = f.blocks();
    a->SetNumberOfValues(static_cast<vtkIdType>(2 + 6 * n + 2 * b));
    double* p = a->GetPointer(0);
    std::fill(p, p + 2 + 6 * n + 2 * b, 0.0);
    p[0] = f.phases();
    p[1] = f.hasBias() ? 1 : 0;
    std::copy(f.sumRgb().begin(), f.sumRgb().end(), p + 2);
    std::copy(f.meanYs().begin(), f.meanYs().end(), p + 2 + 3 * n);
    std::copy(f.m2Ys().begin(), f.m2Ys().end(), p + 2 + 4 * n);
    if (!f.hasBias()) return;
    std::copy(f.meanBiases().begin(), f.meanBiases().end(), p + 2 + 5 * n);
    std::copy(f.blockMeanBiases().begin(), f.blockMeanBiases().end(), p + 2 + 6 * n);
    std::copy(f.blockM2Biases().begin(), f.blockM2Biases().end(), p + 2 + 6 * n + b);
}

Film unpackFilm(const double* p, int w, int h, const std::vector<uint8_t>& view) {
    const size_t n = static_cast<size_t>(w) * h;
    const size_t b = Film::blocksOf(w, h);
    const bool bias = p[1] != 0;
    auto part = [&](size_t from, size_t count) {
        return bias ? std::vector<double>(p + from, p + from + count) : std::vector<double>();
    };
    return Film::fromAccumulators(w, h, view, static_cast<int>(p[0]),
                                  std::vector<double>(p + 2, p + 2 + 3 * n),
                                  std::vector<double>(p + 2 + 3 * n, p + 2 + 4 * n),
                                  std::vector<double>(p + 2 + 4 * n, p + 2 + 5 * n),
                                  part(2 + 5 * n, n), part(2 + 6 * n, b), part(2 + 6 * n + b, b));
}

template <class A>
void addField(vtkFieldData* fd, const char* name, const std::vector<double>& v) {
    vtkNew<A> a;
    a->SetName(name);
    for (double x : v) a->InsertNextValue(x);
    fd->AddArray(a);
}

void addString(vtkFieldData* fd, const char* name, const std::string& v) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    a->InsertNextValue(v);
    fd->AddArray(a);
}

}  // namespace

vtkImphotonRenderer::vtkImphotonRenderer() : Internal(new Internals) {
    this->SetNumberOfInputPorts(2);
    this->SetNumberOfOutputPorts(1);
    this->SetMaterialArrayName("Material");
    this->SetMethod("auto");
}

vtkImphotonRenderer::~vtkImphotonRenderer() {
    this->SetSceneFileName(nullptr);
    this->SetSceneJson(nullptr);
    this->SetMaterialsJson(nullptr);
    this->SetMaterialArrayName(nullptr);
    this->SetDefaultMaterial(nullptr);
    this->SetMethod(nullptr);
    this->SetCamera(nullptr);
}

void vtkImphotonRenderer::AddPointLight(double x, double y, double z, double intensityCd) {
    this->Internal->pointLights.push_back({x, y, z, intensityCd});
    this->Modified();
}

void vtkImphotonRenderer::RemoveAllPointLights() {
    if (this->Internal->pointLights.empty()) return;
    this->Internal->pointLights.clear();
    this->Modified();
}

int vtkImphotonRenderer::GetNumberOfPointLights() const {
    return static_cast<int>(this->Internal->pointLights.size());
}

vtkMTimeType vtkImphotonRenderer::GetMTime() {
    vtkMTimeType t = this->Superclass::GetMTime();
    if (this->Camera) t = std::max(t, this->Camera->GetMTime());
    return t;
}

int vtkImphotonRenderer::FillInputPortInformation(int port, vtkInformation* info) {
    if (port == 0) {
        info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
        info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
        info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
        // Optional: a scene file may bring all the geometry.
        info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
        return 1;
    }
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
}

namespace {

imphoton::vtkfilters::RendererProperties properties(vtkImphotonRenderer* f,
                                                    const std::vector<std::array<double, 4>>& l) {
    imphoton::vtkfilters::RendererProperties p;
    auto str = [](const char* s) { return s ? std::string(s) : std::string(); };
    p.sceneFile = str(f->GetSceneFileName());
    p.sceneJson = str(f->GetSceneJson());
    p.materialsJson = str(f->GetMaterialsJson());
    p.materialArray = str(f->GetMaterialArrayName());
    if (p.materialArray.empty()) p.materialArray = "Material";
    p.defaultMaterial = str(f->GetDefaultMaterial());
    CameraDesc& c = p.camera;
    c.type = f->GetCameraType() == 1 ? CameraType::Fisheye : CameraType::Perspective;
    const double* pos = f->GetCameraPosition();
    const double* fp = f->GetFocalPoint();
    const double* up = f->GetViewUp();
    double angle = f->GetViewAngle();
    if (vtkCamera* cam = f->GetCamera()) {
        pos = cam->GetPosition();
        fp = cam->GetFocalPoint();
        up = cam->GetViewUp();
        angle = cam->GetViewAngle();
        p.cameraOverridesScene = true;
    }
    c.position = {pos[0], pos[1], pos[2]};
    c.lookAt = {fp[0], fp[1], fp[2]};
    c.up = {up[0], up[1], up[2]};
    c.fovDeg = angle;
    c.width = f->GetWidth() > 0 ? f->GetWidth() : 320;
    c.height = f->GetHeight() > 0 ? f->GetHeight() : 240;
    p.width = f->GetWidth();
    p.height = f->GetHeight();
    p.pointLights = l;
    p.skyLuminance = f->GetSkyLuminance();
    RenderOverrides& r = p.render;
    r.method = str(f->GetMethod());
    r.timeS = f->GetTimeBudget();
    r.targetError = f->GetTargetError();
    r.spp = f->GetSamplesPerPixel();
    r.phases = f->GetPhases();
    r.samplesPerPhase = f->GetSamplesPerPhase();
    r.seed = f->GetSeed();
    r.threads = f->GetThreads();
    r.lightPaths = f->GetLightPathsPerPhase();
    return p;
}

std::optional<sky::EnvironmentDesc> environmentOf(vtkInformationVector* in) {
    if (!in || in->GetNumberOfInformationObjects() == 0) return std::nullopt;
    vtkTable* t = vtkTable::GetData(in);
    if (!t) return std::nullopt;
    const std::string who = "vtkImphotonRenderer: ";
    auto e = imphoton::vtkfilters::readEnvironmentFields(t->GetFieldData(), who);
    if (!e)
        throw InputError(who +
                         "the second input is not a vtkImphotonSun table (it has no "
                         "'EnvironmentSite' field data)");
    return e;
}

// Rank 0's film: every rank's accumulators merged in rank order (nullopt on the other
// ranks); the phases each rank rendered go to phasesPerProcess.
std::optional<Film> gatherFilms(vtkMultiProcessController* ctrl, const Film& mine,
                                const std::vector<uint8_t>& view,
                                std::vector<double>* phasesPerProcess) {
    vtkNew<vtkDoubleArray> packed, all;
    packFilm(mine, packed);
    ctrl->Gather(packed, all, 0);
    if (ctrl->GetLocalProcessId() != 0) return std::nullopt;
    const vtkIdType size = packed->GetNumberOfValues();
    const int w = mine.width(), h = mine.height();
    Film merged(w, h, view);
    for (int k = 0; k < ctrl->GetNumberOfProcesses(); ++k) {
        merged.merge(unpackFilm(all->GetPointer(k * size), w, h, view));
        (*phasesPerProcess)[static_cast<size_t>(k)] = all->GetValue(k * size);
    }
    return merged;
}

// The image's point arrays: luminance (the scalars), RGB, the standard error and, for the
// photon methods, the bias estimate.
void writeImageArrays(const Film& film, int w, int h, vtkImageData* output) {
    output->SetExtent(0, w - 1, 0, h - 1, 0, 0);
    output->SetSpacing(1, 1, 1);
    output->SetOrigin(0, 0, 0);
    const vtkIdType n = static_cast<vtkIdType>(w) * h;
    vtkNew<vtkFloatArray> lum, rgb, se, bias;
    lum->SetName("Luminance");
    rgb->SetName("RGB");
    rgb->SetNumberOfComponents(3);
    se->SetName("LuminanceStdErr");
    lum->SetNumberOfValues(n);
    rgb->SetNumberOfTuples(n);
    se->SetNumberOfValues(n);
    bias->SetName("LuminanceBias");
    if (film.hasBias()) bias->SetNumberOfValues(n);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Film rows run from the top, VTK's from the bottom.
            const size_t i = static_cast<size_t>(h - 1 - y) * w + x;
            const vtkIdType j = static_cast<vtkIdType>(y) * w + x;
            lum->SetValue(j, static_cast<float>(film.meanY(i)));
            const Rgb c = film.mean(i);
            rgb->SetTypedTuple(j, &c.r);
            se->SetValue(j, static_cast<float>(film.stdErrY(i)));
            if (film.hasBias()) bias->SetValue(j, static_cast<float>(film.meanBiasY(i)));
        }
    output->GetPointData()->SetScalars(lum);
    output->GetPointData()->AddArray(rgb);
    output->GetPointData()->AddArray(se);
    if (film.hasBias()) output->GetPointData()->AddArray(bias);
}

// How the work was shared: the number of processes and the phases each rendered.
struct TeamShare {
    int ranks;
    std::vector<double> phasesPerProcess;
};

// The field data: the convergence log, the method, the stop reason, the error history, the
// team, and what the glare and contrast filters need to read the image.
void writeFieldData(const RenderResult& r, const RenderSettings& requested,
                    const imphoton::vtkfilters::AssembledScene& as, const SceneBuildReport& report,
                    const Camera& camera, const TeamShare& team, vtkFieldData* fd) {
    io::LogContext ctx;
    ctx.scenePath = as.label;
    ctx.width = camera.width();
    ctx.height = camera.height();
    ctx.triangles = report.triangles;
    ctx.lights = as.file.scene.lights.size();
    addString(fd, "ConvergenceLog", io::convergenceLogJson(r, requested, ctx));
    addString(fd, "Method", r.method);
    addString(fd, "StopReason", r.stopReason);
    addField<vtkDoubleArray>(fd, "RelativeError", {r.film.totalRelativeError()});
    std::vector<double> times, errors;
    for (const PhaseRecord& rec : r.phases) {
        times.push_back(rec.timeS);
        errors.push_back(rec.estimatedError);
    }
    addField<vtkDoubleArray>(fd, "PhaseTime", times);
    addField<vtkDoubleArray>(fd, "PhaseError", errors);
    addField<vtkDoubleArray>(fd, "Processes", {static_cast<double>(team.ranks)});
    addField<vtkDoubleArray>(fd, "PhasesPerProcess", team.phasesPerProcess);
    // What the glare and contrast filters need to read the image.
    const CameraDesc& cd = as.file.scene.camera;
    addString(fd, "Projection",
              cd.type == CameraType::Perspective              ? "perspective"
              : cd.projection == FisheyeProjection::Equisolid ? "equisolid"
                                                              : "equidistant");
    addField<vtkDoubleArray>(fd, "FieldOfView", {cd.fovDeg});
    addField<vtkDoubleArray>(fd, "PixelSolidAngle", {camera.pixelSolidAngle()});
}

}  // namespace

int vtkImphotonRenderer::RequestInformation(vtkInformation*, vtkInformationVector** inputVector,
                                            vtkInformationVector* outputVector) {
    // The image size needs the camera: parse the scene without its geometry. Errors are left
    // to RequestData, which reports them once.
    int w = this->Width > 0 ? this->Width : 320, h = this->Height > 0 ? this->Height : 240;
    try {
        const auto as = imphoton::vtkfilters::assembleScene(
            properties(this, this->Internal->pointLights), nullptr, false);
        w = as.file.scene.camera.width;
        h = as.file.scene.camera.height;
    } catch (const std::exception&) {
    }
    (void)inputVector;
    vtkInformation* out = outputVector->GetInformationObject(0);
    const int extent[6] = {0, w - 1, 0, h - 1, 0, 0};
    out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    const double spacing[3] = {1, 1, 1}, origin[3] = {0, 0, 0};
    out->Set(vtkDataObject::SPACING(), spacing, 3);
    out->Set(vtkDataObject::ORIGIN(), origin, 3);
    vtkDataObject::SetPointDataActiveScalarInfo(out, VTK_FLOAT, 1);
    return 1;
}

int vtkImphotonRenderer::RequestUpdateExtent(vtkInformation*, vtkInformationVector** inputVector,
                                             vtkInformationVector*) {
    // Every rank renders the whole scene (its share of the phases): ask for all of the input,
    // not this rank's piece.
    for (int port = 0; port < 2; ++port)
        for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i) {
            vtkInformation* in = inputVector[port]->GetInformationObject(i);
            in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
            in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
            in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
            if (in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
                in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
                        in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
        }
    return 1;
}

int vtkImphotonRenderer::RequestData(vtkInformation*, vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector) {
    vtkImageData* output = vtkImageData::GetData(outputVector);
    output->Initialize();
    this->LastRelativeError = 0;
    this->LastPhases = 0;
    this->LastTime = 0;
    vtkMultiProcessController* ctrl = vtkMultiProcessController::GetGlobalController();
    const int ranks = ctrl && this->SplitPhasesAcrossProcesses ? ctrl->GetNumberOfProcesses() : 1;
    const int rank = ranks > 1 ? ctrl->GetLocalProcessId() : 0;
    imphoton::vtkfilters::AssembledScene as;
    SceneBuildReport report;
    std::unique_ptr<Scene> scene;
    RenderSettings requested;
    RenderResult r;
    int w = 0, h = 0;
    std::vector<double> phasesPerProcess(static_cast<size_t>(ranks), 0.0);
    std::string failure;
    try {
        auto p = properties(this, this->Internal->pointLights);
        p.environment = environmentOf(inputVector[1]);
        as = imphoton::vtkfilters::assembleScene(p, vtkDataObject::GetData(inputVector[0]), true);
        scene = Scene::build(as.file.scene, &report);
        if (as.file.hud) hud::verifyHud(*scene, *as.file.hud, as.label);
        for (const auto& w : as.file.warnings) vtkWarningMacro(<< w);
        for (const auto& w : report.warnings) vtkWarningMacro(<< w);

        RenderSettings s = as.file.render;
        requested = s;
        InterruptFlags flags;
        w = scene->camera().width();
        h = scene->camera().height();
        if (shareOfPhases(s, rank, ranks)) {
            this->UpdateProgress(0.0);
            r = render(*scene, s, &flags, [&](const RenderResult& rr, const RenderSettings& ss) {
                const PhaseRecord& last = rr.phases.back();
                const double left = estimateRemaining(rr, ss);
                char text[160];
                std::snprintf(text, sizeof text, "phase %d: estimated error %.2f %% after %.1f s",
                              last.phase, 100 * last.estimatedError, last.timeS);
                this->SetProgressText(text);
                this->UpdateProgress(left >= 0 ? last.timeS / (last.timeS + left) : 0.5);
                if (this->GetAbortExecute()) flags.stop = true;
            });
        } else {
            r.film = Film(w, h, scene->camera().viewMask());
            r.stopReason = "no phase left for this rank";
        }
    } catch (const std::exception& e) {
        failure = e.what();
    }
    // Every rank must reach the gather: first agree that all of them have a film.
    if (ranks > 1) {
        const int ok = failure.empty() ? 1 : 0;
        int allOk = 0;
        ctrl->AllReduce(&ok, &allOk, 1, vtkCommunicator::MIN_OP);
        if (!allOk && failure.empty())
            failure = "vtkImphotonRenderer: another MPI rank failed (its error names the cause)";
    }
    if (!failure.empty()) {
        output->Initialize();
        vtkErrorMacro(<< failure);
        this->SetErrorCode(vtkErrorCode::UserError);
        return 1;
    }
    try {
        if (ranks > 1) {
            // Rank 0 gathers every rank's accumulators and merges them in rank order.
            std::optional<Film> merged =
                gatherFilms(ctrl, r.film, scene->camera().viewMask(), &phasesPerProcess);
            if (!merged) return 1;  // the image is emitted once, by rank 0
            r.film = std::move(*merged);
        }
        if (ranks == 1) phasesPerProcess[0] = r.film.phases();
        for (const std::string& w : r.warnings) vtkWarningMacro(<< w);
        const Film& film = r.film;
        this->LastRelativeError = film.totalRelativeError();
        this->LastPhases = film.phases();
        this->LastTime = r.totalTimeS;

        writeImageArrays(film, w, h, output);

        writeFieldData(r, requested, as, report, scene->camera(),
                       {ranks, std::move(phasesPerProcess)}, output->GetFieldData());
        this->UpdateProgress(1.0);
    } catch (const std::exception& e) {
        output->Initialize();
        vtkErrorMacro(<< e.what());
        this->SetErrorCode(vtkErrorCode::UserError);
    }
    return 1;
}

void vtkImphotonRenderer::PrintSelf(ostream& os, vtkIndent indent) {
    this->Superclass::PrintSelf(os, indent);
    auto s = [](const char* c) { return c ? c : "(none)"; };
    os << indent << "SceneFileName: " << s(this->SceneFileName) << "\n";
    os << indent << "SceneJson: " << (this->SceneJson ? "(set)" : "(none)") << "\n";
    os << indent << "MaterialsJson: " << (this->MaterialsJson ? "(set)" : "(none)") << "\n";
    os << indent << "MaterialArrayName: " << s(this->MaterialArrayName) << "\n";
    os << indent << "DefaultMaterial: " << s(this->DefaultMaterial) << "\n";
    os << indent << "CameraPosition: " << this->CameraPosition[0] << " " << this->CameraPosition[1]
       << " " << this->CameraPosition[2] << "\n";
    os << indent << "FocalPoint: " << this->FocalPoint[0] << " " << this->FocalPoint[1] << " "
       << this->FocalPoint[2] << "\n";
    os << indent << "ViewUp: " << this->ViewUp[0] << " " << this->ViewUp[1] << " "
       << this->ViewUp[2] << "\n";
    os << indent << "ViewAngle: " << this->ViewAngle << "\n";
    os << indent << "CameraType: " << (this->CameraType ? "fisheye" : "perspective") << "\n";
    os << indent << "Camera: " << (this->Camera ? "(set)" : "(none)") << "\n";
    os << indent << "Width: " << this->Width << "\nHeight: " << this->Height << "\n";
    os << indent << "PointLights: " << this->Internal->pointLights.size() << "\n";
    os << indent << "SkyLuminance: " << this->SkyLuminance << "\n";
    os << indent << "Method: " << s(this->Method) << "\n";
    os << indent << "TimeBudget: " << this->TimeBudget << "\n";
    os << indent << "TargetError: " << this->TargetError << "\n";
    os << indent << "Phases: " << this->Phases << "\n";
    os << indent << "SamplesPerPhase: " << this->SamplesPerPhase << "\n";
    os << indent << "SamplesPerPixel: " << this->SamplesPerPixel << "\n";
    os << indent << "LightPathsPerPhase: " << this->LightPathsPerPhase << "\n";
    os << indent << "Seed: " << this->Seed << "\n";
    os << indent << "Threads: " << this->Threads << "\n";
    os << indent << "SplitPhasesAcrossProcesses: " << this->SplitPhasesAcrossProcesses << "\n";
}

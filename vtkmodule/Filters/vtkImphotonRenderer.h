/**
 * @class vtkImphotonRenderer
 * @brief Luminance image (cd/m²) of VTK geometry by imphoton's physically based renderer.
 *
 * Input 0: vtkPolyData, any other vtkDataSet (its outer surface is used) or a composite
 * dataset (vtkMultiBlockDataSet, vtkPartitionedDataSetCollection, ...); optional when the
 * scene file brings objects of its own (empty input is then fine). Each block's
 * material comes from an array named MaterialArrayName ("Material"): in the block's cell
 * data (one material per cell) or field data (one for the block), holding material names
 * or integer ids into MaterialsJson given as an array. Polygons, quads and strips are
 * triangulated; point normals and texture coordinates are carried over.
 *
 * Input 1 (optional): the vtkTable of vtkImphotonSun; its sun and CIE sky light the scene.
 *
 * Materials, lights, environment, camera and render settings can also come from a scene
 * file (SceneFileName) or its text (SceneJson), read by the same parser as the CLI; the
 * scene file's own objects are rendered too. The properties below override it: a vtkCamera
 * (SetCamera) replaces the scene's camera; the camera properties are used when the scene
 * has none; Width/Height > 0 set the image size; render settings set >= 0 replace the
 * file's.
 *
 * Output: vtkImageData (Width x Height x 1, row 0 at the bottom as in VTK) with point arrays
 * "Luminance" (cd/m²), "RGB" (cd/m² per channel), "LuminanceStdErr" (the error bar of the
 * mean over phases) and, for pm and cpim, "LuminanceBias" (the estimated density-estimation
 * bias, signed), and field data "ConvergenceLog" (the CLI's JSON log), "Method",
 * "StopReason", "RelativeError", "PhaseTime" and "PhaseError" (this process's phases),
 * "Processes" and "PhasesPerProcess", and for the metric filters "Projection",
 * "FieldOfView" and "PixelSolidAngle".
 *
 * The render runs in phases; after each, a progress event reports the estimated error and
 * AbortExecute ends the render after the running phase. Under MPI (pvbatch with several
 * ranks, or any vtkMultiProcessController as the global controller) each rank renders its
 * own share of the phases — rank r the phases r, r + P, r + 2P, ... of one render with the
 * requested total — and rank 0 merges the films and emits the image; the other ranks emit an
 * empty image. Errors (no material array, an unknown material, an empty dataset, cells that
 * cannot be triangulated, bad settings) are reported with vtkErrorMacro and leave the output
 * empty.
 */
#ifndef vtkImphotonRenderer_h
#define vtkImphotonRenderer_h

#include "ImphotonFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <memory>

class vtkCamera;

class IMPHOTONFILTERS_EXPORT vtkImphotonRenderer : public vtkImageAlgorithm {
  public:
    static vtkImphotonRenderer* New();
    vtkTypeMacro(vtkImphotonRenderer, vtkImageAlgorithm);
    void PrintSelf(ostream& os, vtkIndent indent) override;

    ///@{
    /// A scene file, or its JSON text, for materials, lights, environment, camera and settings.
    vtkSetStringMacro(SceneFileName);
    vtkGetStringMacro(SceneFileName);
    vtkSetStringMacro(SceneJson);
    vtkGetStringMacro(SceneJson);
    ///@}

    ///@{
    /// Named materials as in the scene file's "materials" block, or an array of materials
    /// each with a "name" (numeric material ids are positions in that array).
    vtkSetStringMacro(MaterialsJson);
    vtkGetStringMacro(MaterialsJson);
    /// Name of the cell-data or field-data array that gives each block its material.
    vtkSetStringMacro(MaterialArrayName);
    vtkGetStringMacro(MaterialArrayName);
    /// Material of blocks without that array; empty (default): such blocks are an error.
    vtkSetStringMacro(DefaultMaterial);
    vtkGetStringMacro(DefaultMaterial);
    ///@}

    ///@{
    /// Camera, world coordinates in metres; ViewAngle is the vertical field of view in
    /// degrees (fisheye: the full angle of the image circle).
    vtkSetVector3Macro(CameraPosition, double);
    vtkGetVector3Macro(CameraPosition, double);
    vtkSetVector3Macro(FocalPoint, double);
    vtkGetVector3Macro(FocalPoint, double);
    vtkSetVector3Macro(ViewUp, double);
    vtkGetVector3Macro(ViewUp, double);
    vtkSetClampMacro(ViewAngle, double, 0.001, 360.0);
    vtkGetMacro(ViewAngle, double);
    /// 0: perspective (default), 1: fisheye (equidistant).
    vtkSetClampMacro(CameraType, int, 0, 1);
    vtkGetMacro(CameraType, int);
    /// Position, focal point, view up and view angle of a vtkCamera, overriding the above and
    /// the scene file's camera. nullptr (default): not used.
    void SetCamera(vtkCamera* camera);
    vtkGetObjectMacro(Camera, vtkCamera);
    /// Image size in pixels; 0 (default): the scene file's, or 320 x 240.
    vtkSetClampMacro(Width, int, 0, 16384);
    vtkGetMacro(Width, int);
    vtkSetClampMacro(Height, int, 0, 16384);
    vtkGetMacro(Height, int);
    ///@}

    ///@{
    /// Isotropic point lights: position (m) and luminous intensity (cd).
    void AddPointLight(double x, double y, double z, double intensityCd);
    void RemoveAllPointLights();
    int GetNumberOfPointLights() const;
    /// A uniform sky of this luminance (cd/m²); 0 (default): none.
    vtkSetClampMacro(SkyLuminance, double, 0.0, VTK_DOUBLE_MAX);
    vtkGetMacro(SkyLuminance, double);
    ///@}

    ///@{
    /// "auto" (default), "pt", "pm" or "cpim".
    vtkSetStringMacro(Method);
    vtkGetStringMacro(Method);
    /// Wall-time budget in seconds; negative (default): the scene file's.
    vtkSetMacro(TimeBudget, double);
    vtkGetMacro(TimeBudget, double);
    /// Stop at this estimated relative error; negative (default): the scene file's.
    vtkSetMacro(TargetError, double);
    vtkGetMacro(TargetError, double);
    /// Total number of phases; negative (default): the scene file's. Without any limit the
    /// renderer's default (16 phases) applies.
    vtkSetMacro(Phases, int);
    vtkGetMacro(Phases, int);
    /// Samples per pixel in one phase; 0 or negative (default): the scene file's (4).
    vtkSetMacro(SamplesPerPhase, int);
    vtkGetMacro(SamplesPerPhase, int);
    /// Stop after this many samples per pixel in total; negative (default): the scene file's.
    vtkSetMacro(SamplesPerPixel, int);
    vtkGetMacro(SamplesPerPixel, int);
    /// pm and cpim: light paths per phase; 0: balanced against the camera samples every
    /// phase; negative (default): the scene file's.
    vtkSetMacro(LightPathsPerPhase, vtkIdType);
    vtkGetMacro(LightPathsPerPhase, vtkIdType);
    /// Random seed; negative (default): the scene file's (1).
    vtkSetMacro(Seed, int);
    vtkGetMacro(Seed, int);
    /// Threads; 0 (default): all cores.
    vtkSetClampMacro(Threads, int, 0, 1024);
    vtkGetMacro(Threads, int);
    /// Split the phases across MPI ranks (default on); off: every rank renders alone.
    vtkSetMacro(SplitPhasesAcrossProcesses, bool);
    vtkGetMacro(SplitPhasesAcrossProcesses, bool);
    vtkBooleanMacro(SplitPhasesAcrossProcesses, bool);
    ///@}

    ///@{
    /// Of the last render: estimated relative error (noise and, for pm and cpim, bias:
    /// Film::totalRelativeError), phases (summed over ranks), wall time.
    vtkGetMacro(LastRelativeError, double);
    vtkGetMacro(LastPhases, int);
    vtkGetMacro(LastTime, double);
    ///@}

    vtkMTimeType GetMTime() override;

  protected:
    vtkImphotonRenderer();
    ~vtkImphotonRenderer() override;

    int FillInputPortInformation(int port, vtkInformation* info) override;
    int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
    int RequestUpdateExtent(vtkInformation*, vtkInformationVector**,
                            vtkInformationVector*) override;
    int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

    char* SceneFileName = nullptr;
    char* SceneJson = nullptr;
    char* MaterialsJson = nullptr;
    char* MaterialArrayName = nullptr;
    char* DefaultMaterial = nullptr;
    double CameraPosition[3] = {0, -3, 1};
    double FocalPoint[3] = {0, 0, 1};
    double ViewUp[3] = {0, 0, 1};
    double ViewAngle = 40;
    int CameraType = 0;
    vtkCamera* Camera = nullptr;
    int Width = 0, Height = 0;
    double SkyLuminance = 0;
    char* Method = nullptr;
    double TimeBudget = -1, TargetError = -1;
    int Phases = -1, SamplesPerPhase = -1, SamplesPerPixel = -1, Seed = -1, Threads = 0;
    vtkIdType LightPathsPerPhase = -1;
    bool SplitPhasesAcrossProcesses = true;
    double LastRelativeError = 0, LastTime = 0;
    int LastPhases = 0;

  private:
    vtkImphotonRenderer(const vtkImphotonRenderer&) = delete;
    void operator=(const vtkImphotonRenderer&) = delete;
    struct Internals;
    std::unique_ptr<Internals> Internal;
};

#endif

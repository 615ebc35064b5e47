// The VTK filters in pipelines: closed forms, agreement with the library and the CLI, and the
// errors bad input must give (a VTK error and an empty output, never a crash).
#include <gtest/gtest.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPartitionedDataSet.h>
#include <vtkPartitionedDataSetCollection.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "imphoton/analysis/glare.h"
#include "imphoton/io/exr.h"
#include "vtkImphotonContrast.h"
#include "vtkImphotonGlare.h"
#include "vtkImphotonRenderer.h"
#include "vtkImphotonSun.h"

using namespace imphoton;
namespace fs = std::filesystem;
constexpr double kPiD = std::numbers::pi;

namespace {

// Collects the ErrorEvents of a filter (an observer also keeps VTK from printing them).
struct ErrorLog {
    std::string text;
    vtkNew<vtkCallbackCommand> cb;
    explicit ErrorLog(vtkObject* o) {
        cb->SetClientData(this);
        cb->SetCallback([](vtkObject*, unsigned long, void* self, void* msg) {
            static_cast<ErrorLog*>(self)->text += static_cast<const char*>(msg);
        });
        o->AddObserver(vtkCommand::ErrorEvent, cb);
    }
};

void setName(vtkDataObject* d, const char* array, const char* material) {
    vtkNew<vtkStringArray> a;
    a->SetName(array);
    a->InsertNextValue(material);
    d->GetFieldData()->AddArray(a);
}

vtkSmartPointer<vtkPolyData> plane(double x0, double x1, double y0, double y1,
                                   const char* material = nullptr) {
    vtkNew<vtkPlaneSource> p;
    p->SetOrigin(x0, y0, 0);
    p->SetPoint1(x1, y0, 0);
    p->SetPoint2(x0, y1, 0);
    p->Update();
    vtkSmartPointer<vtkPolyData> pd = p->GetOutput();
    if (material) setName(pd, "Material", material);
    return pd;
}

// The point-source plane of data/scenes/analytic/point_plane.json.
void pointPlaneSetup(vtkImphotonRenderer* r) {
    r->SetMaterialsJson(R"({"grey": {"type": "diffuse", "reflectance": 0.5}})");
    r->AddPointLight(0, 0, 1, 100);
    r->SetCameraPosition(0, 0, 3);
    r->SetFocalPoint(0, 0, 0);
    r->SetViewUp(0, 1, 0);
    r->SetViewAngle(30);
    r->SetWidth(32);
    r->SetHeight(32);
    r->SetMethod("pt");
    r->SetPhases(6);
}

// Mean luminance and its standard error over a pixel box [x0, x1) x [y0, y1).
std::pair<double, double> region(vtkImageData* img, int x0, int x1, int y0, int y1) {
    int d[3];
    img->GetDimensions(d);
    vtkDataArray* y = img->GetPointData()->GetArray("Luminance");
    vtkDataArray* se = img->GetPointData()->GetArray("LuminanceStdErr");
    double s = 0, v = 0;
    int n = 0;
    for (int j = y0; j < y1; ++j)
        for (int i = x0; i < x1; ++i, ++n) {
            s += y->GetTuple1(j * d[0] + i);
            v += std::pow(se->GetTuple1(j * d[0] + i), 2);
        }
    return {s / n, std::sqrt(v) / n};
}

double pointPlaneMean() {
    const double rho = 0.5, I = 100, h = 1, a = 3 * std::tan(15 * kPiD / 180);
    const double omega = 4 * std::asin(a * a / (a * a + h * h));
    return rho * I * omega / (kPiD * 4 * a * a);
}

}  // namespace

TEST(VtkRenderer, PointSourcePlaneMatchesTheClosedForm) {
    vtkNew<vtkPlaneSource> source;  // in a pipeline, not as data
    source->SetOrigin(-3, -3, 0);
    source->SetPoint1(3, -3, 0);
    source->SetPoint2(-3, 3, 0);
    vtkNew<vtkImphotonRenderer> r;
    r->SetInputConnection(source->GetOutputPort());
    r->SetDefaultMaterial("grey");
    pointPlaneSetup(r);
    r->Update();
    vtkImageData* img = r->GetOutput();
    int d[3];
    img->GetDimensions(d);
    ASSERT_EQ(d[0], 32);
    ASSERT_EQ(d[1], 32);
    const auto all = region(img, 0, 32, 0, 32);
    const double exact = pointPlaneMean();
    EXPECT_LE(std::fabs(all.first - exact), 4 * all.second + 1e-6 * exact)
        << all.first << " +- " << all.second << " vs " << exact;
    // The foot of the source, at the image centre: rho I / (pi h²) within the pixel spread.
    EXPECT_NEAR(region(img, 15, 17, 15, 17).first, 50 / kPiD, 0.005 * 50 / kPiD);
    EXPECT_EQ(r->GetLastPhases(), 6);
    auto* log =
        vtkStringArray::SafeDownCast(img->GetFieldData()->GetAbstractArray("ConvergenceLog"));
    ASSERT_NE(log, nullptr);
    EXPECT_NE(log->GetValue(0).find("\"method\""), std::string::npos);
    EXPECT_EQ(img->GetPointData()->GetArray("RGB")->GetNumberOfComponents(), 3);
}

TEST(VtkRenderer, BlocksTakeTheirMaterialsFromFieldAndCellData) {
    // Two halves of the plane, reflectance 0.5 (field data, by name) and 0.25 (cell data, by
    // id into a material array): mirror-symmetric pixels differ by exactly a factor of 2.
    vtkNew<vtkMultiBlockDataSet> mb;
    mb->SetBlock(0, plane(-3, 0, -3, 3, "grey"));
    auto right = plane(0, 3, -3, 3);
    vtkNew<vtkIntArray> ids;
    ids->SetName("Material");
    for (vtkIdType c = 0; c < right->GetNumberOfCells(); ++c) ids->InsertNextValue(1);
    right->GetCellData()->AddArray(ids);
    mb->SetBlock(1, right);
    vtkNew<vtkImphotonRenderer> r;
    r->SetInputData(mb);
    pointPlaneSetup(r);
    r->SetMaterialsJson(R"([{"name": "grey", "type": "diffuse", "reflectance": 0.5},
                            {"name": "dark", "type": "diffuse", "reflectance": 0.25}])");
    r->SetPhases(8);
    r->Update();
    vtkImageData* img = r->GetOutput();
    ASSERT_EQ(img->GetNumberOfPoints(), 32 * 32);
    const auto left = region(img, 2, 14, 2, 30), rightHalf = region(img, 18, 30, 2, 30);
    EXPECT_NEAR(left.first / rightHalf.first, 2.0,
                4 * 2 * std::hypot(left.second / left.first, rightHalf.second / rightHalf.first));
}

TEST(VtkRenderer, APartitionedDataSetCollectionRendersLikeItsPolyData) {
    // Two partitions of one plane, the material on the collection: the closed form again.
    vtkNew<vtkPartitionedDataSet> parts;
    parts->SetPartition(0, plane(-3, 0, -3, 3));
    parts->SetPartition(1, plane(0, 3, -3, 3));
    vtkNew<vtkPartitionedDataSetCollection> pdc;
    pdc->SetPartitionedDataSet(0, parts);
    setName(pdc, "Material", "grey");
    vtkNew<vtkImphotonRenderer> r;
    r->SetInputData(pdc);
    pointPlaneSetup(r);
    r->Update();
    const auto all = region(r->GetOutput(), 0, 32, 0, 32);
    const double exact = pointPlaneMean();
    EXPECT_LE(std::fabs(all.first - exact), 4 * all.second + 1e-6 * exact)
        << all.first << " +- " << all.second << " vs " << exact;
}

TEST(VtkRenderer, AVtkCameraReplacesTheCameraProperties) {
    vtkNew<vtkImphotonRenderer> r;
    r->SetInputData(plane(-3, 3, -3, 3, "grey"));
    pointPlaneSetup(r);
    r->SetCameraPosition(10, 10, 10);  // would see nothing useful
    vtkNew<vtkCamera> cam;
    cam->SetPosition(0, 0, 3);
    cam->SetFocalPoint(0, 0, 0);
    cam->SetViewUp(0, 1, 0);
    cam->SetViewAngle(30);
    r->SetCamera(cam);
    r->Update();
    EXPECT_NEAR(region(r->GetOutput(), 15, 17, 15, 17).first, 50 / kPiD, 0.005 * 50 / kPiD);
}

TEST(VtkRenderer, AbortEndsTheRenderAfterTheRunningPhase) {
    vtkNew<vtkImphotonRenderer> r;
    r->SetInputData(plane(-3, 3, -3, 3, "grey"));
    pointPlaneSetup(r);
    r->SetPhases(50);
    vtkNew<vtkCallbackCommand> abortOnFirstPhase;
    abortOnFirstPhase->SetCallback([](vtkObject* o, unsigned long, void*, void*) {
        auto* alg = static_cast<vtkAlgorithm*>(o);
        if (alg->GetProgress() > 0) alg->SetAbortExecute(1);
    });
    r->AddObserver(vtkCommand::ProgressEvent, abortOnFirstPhase);
    r->Update();
    EXPECT_EQ(r->GetLastPhases(), 1);
    auto* stop = vtkStringArray::SafeDownCast(
        r->GetOutput()->GetFieldData()->GetAbstractArray("StopReason"));
    ASSERT_NE(stop, nullptr);
    EXPECT_EQ(stop->GetValue(0), "interrupted");
}

TEST(VtkRenderer, SameSceneSameSeedGivesTheCliImageBitForBit) {
    const std::string dir = IMPHOTON_TEST_DATA_DIR;
    const fs::path exr = fs::temp_directory_path() / "imphoton_vtk_cli_equality.exr";
    const std::string cmd = std::string(IMPHOTON_CLI) + " render " + dir +
                            "/point_plane_obj.json -o " + exr.string() + " --quiet > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const io::ExrLuminance cli = io::readExrLuminance(exr.string());

    // The same file without its objects; the mesh through vtkOBJReader instead.
    std::ifstream f(dir + "/point_plane_obj.json");
    nlohmann::json scene = nlohmann::json::parse(f);
    scene.erase("objects");
    vtkNew<vtkOBJReader> obj;
    obj->SetFileName((dir + "/plane.obj").c_str());
    vtkNew<vtkImphotonRenderer> r;
    r->SetInputConnection(obj->GetOutputPort());
    r->SetSceneJson(scene.dump().c_str());
    r->SetDefaultMaterial("grey");
    r->Update();
    vtkImageData* img = r->GetOutput();
    ASSERT_EQ(img->GetNumberOfPoints(), static_cast<vtkIdType>(cli.width) * cli.height);
    vtkDataArray* y = img->GetPointData()->GetArray("Luminance");
    size_t lit = 0;
    for (int j = 0; j < cli.height; ++j)
        for (int i = 0; i < cli.width; ++i) {
            const float v = static_cast<float>(y->GetTuple1((cli.height - 1 - j) * cli.width + i));
            ASSERT_EQ(v, cli.Y[static_cast<size_t>(j) * cli.width + i]) << i << ", " << j;
            lit += v > 0;
        }
    EXPECT_EQ(lit, static_cast<size_t>(cli.width) * cli.height);
    fs::remove(exr);
}

TEST(VtkRenderer, ASceneFileMayBringAllTheGeometry) {
    // No input at all: the scene file's own objects are rendered (here the point-source
    // plane as a mesh file), and the closed form holds.
    vtkNew<vtkImphotonRenderer> r;
    r->SetSceneFileName(IMPHOTON_TEST_DATA_DIR "/point_plane_obj.json");
    r->Update();
    const auto all = region(r->GetOutput(), 0, 32, 0, 32);
    const double exact = pointPlaneMean();
    EXPECT_LE(std::fabs(all.first - exact), 4 * all.second + 1e-6 * exact)
        << all.first << " +- " << all.second << " vs " << exact;
    // Without a scene file's objects, no input is an error.
    vtkNew<vtkImphotonRenderer> none;
    ErrorLog errors(none);
    pointPlaneSetup(none);
    none->Update();
    EXPECT_NE(errors.text.find("vtkImphotonRenderer: no input geometry"), std::string::npos)
        << errors.text;
    EXPECT_EQ(none->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(VtkRenderer, PhotonMethodsAddTheirBiasEstimate) {
    // The Cornell box has indirect light: pm's photon estimate, and so its bias estimate, in
    // LuminanceBias; the path tracer has none. The filter's error is the log's, noise and bias.
    for (const char* m : {"pm", "pt"}) {
        vtkNew<vtkImphotonRenderer> r;
        r->SetSceneFileName(IMPHOTON_TEST_DATA_DIR "/../../../data/scenes/cornell.json");
        r->SetWidth(32);
        r->SetHeight(32);
        r->SetMethod(m);
        r->SetPhases(4);
        r->Update();
        vtkImageData* img = r->GetOutput();
        vtkDataArray* bias = img->GetPointData()->GetArray("LuminanceBias");
        auto* log =
            vtkStringArray::SafeDownCast(img->GetFieldData()->GetAbstractArray("ConvergenceLog"));
        ASSERT_NE(log, nullptr);
        const auto last = nlohmann::json::parse(log->GetValue(0))["phases"].back();
        const double noise = last["noise_error"], biasError = last["bias_error"];
        EXPECT_DOUBLE_EQ(r->GetLastRelativeError(), last["estimated_error"].get<double>()) << m;
        EXPECT_DOUBLE_EQ(r->GetLastRelativeError(), std::hypot(noise, biasError)) << m;
        if (std::string(m) == "pt") {
            EXPECT_EQ(bias, nullptr);
            EXPECT_EQ(biasError, 0.0);
            continue;
        }
        ASSERT_NE(bias, nullptr);
        ASSERT_EQ(bias->GetNumberOfTuples(), 32 * 32);
        double range[2];
        bias->GetRange(range);
        EXPECT_LT(range[0], range[1]);  // estimated per pixel, not a constant
    }
}

TEST(VtkRenderer, BadInputSetsAnErrorAndAnEmptyOutput) {
    struct Case {
        std::string name;
        vtkSmartPointer<vtkDataObject> input;
        std::string materials, expected;
    };
    std::vector<Case> cases;
    cases.push_back({"no material array", plane(-1, 1, -1, 1),
                     R"({"grey": {"type": "diffuse", "reflectance": 0.5}})",
                     "vtkImphotonRenderer: input: no material: give it a field-data or cell-data "
                     "array 'Material' (material names, or ids into MaterialsJson), or set "
                     "DefaultMaterial"});
    cases.push_back({"unknown material", plane(-1, 1, -1, 1, "steel"),
                     R"({"grey": {"type": "diffuse", "reflectance": 0.5}})",
                     "vtkImphotonRenderer: input: unknown material 'steel' (known: grey)"});
    cases.push_back({"empty dataset", vtkSmartPointer<vtkPolyData>::New(), "",
                     "vtkImphotonRenderer: input: the dataset is empty (no points)"});
    {
        // A polygon whose points are all on one line cannot be triangulated.
        vtkNew<vtkPoints> pts;
        pts->InsertNextPoint(0, 0, 0);
        pts->InsertNextPoint(1, 0, 0);
        pts->InsertNextPoint(2, 0, 0);
        pts->InsertNextPoint(3, 0, 0);
        vtkNew<vtkCellArray> polys;
        const vtkIdType ids[4] = {0, 1, 2, 3};
        polys->InsertNextCell(4, ids);
        auto pd = vtkSmartPointer<vtkPolyData>::New();
        pd->SetPoints(pts);
        pd->SetPolys(polys);
        setName(pd, "Material", "grey");
        cases.push_back({"degenerate polygon", pd,
                         R"({"grey": {"type": "diffuse", "reflectance": 0.5}})",
                         "vtkImphotonRenderer: input: cell 0 (quad with 4 points) cannot be "
                         "triangulated: its points are collinear or coincide"});
        // A polygon of two points is not a surface.
        vtkNew<vtkCellArray> two;
        two->InsertNextCell(2, ids);
        auto pd2 = vtkSmartPointer<vtkPolyData>::New();
        pd2->SetPoints(pts);
        pd2->SetPolys(two);
        setName(pd2, "Material", "grey");
        cases.push_back({"two-point polygon", pd2,
                         R"({"grey": {"type": "diffuse", "reflectance": 0.5}})",
                         "vtkImphotonRenderer: input: cell 0 (polygon with 2 points) cannot be "
                         "triangulated"});
    }
    {
        vtkNew<vtkPoints> pts;
        pts->InsertNextPoint(0, 0, 0);
        pts->InsertNextPoint(1, 0, 0);
        vtkNew<vtkCellArray> lines;
        const vtkIdType ids[2] = {0, 1};
        lines->InsertNextCell(2, ids);
        auto pd = vtkSmartPointer<vtkPolyData>::New();
        pd->SetPoints(pts);
        pd->SetLines(lines);
        setName(pd, "Material", "grey");
        cases.push_back({"lines only", pd, R"({"grey": {"type": "diffuse", "reflectance": 0.5}})",
                         "vtkImphotonRenderer: input: contains no surface cells (1 cells, none a "
                         "polygon or a strip)"});
    }
    cases.push_back({"bad materials JSON", plane(-1, 1, -1, 1, "grey"), "{grey",
                     "vtkImphotonRenderer: MaterialsJson: not valid JSON"});
    cases.push_back({"bad material key", plane(-1, 1, -1, 1, "grey"),
                     R"({"grey": {"type": "diffuse", "reflectance": 2}})",
                     "vtkImphotonRenderer: materials.grey.reflectance: must be <= 1"});
    for (const Case& c : cases) {
        vtkNew<vtkImphotonRenderer> r;
        ErrorLog errors(r);
        r->SetInputData(c.input);
        pointPlaneSetup(r);
        r->SetMaterialsJson(c.materials.c_str());
        r->Update();
        EXPECT_NE(errors.text.find(c.expected), std::string::npos)
            << c.name << ": got '" << errors.text << "'";
        EXPECT_EQ(r->GetOutput()->GetNumberOfPoints(), 0) << c.name;
    }
}

TEST(VtkSun, ReproducesTheSpaWorkedExampleAndLightsTheRenderer) {
    // Reda & Andreas 2004, table A5.1: Golden, Colorado, 17 October 2003 12:30:30 -07:00.
    vtkNew<vtkImphotonSun> sun;
    sun->SetLatitude(39.742476);
    sun->SetLongitude(-105.1786);
    sun->SetElevation(1830.14);
    sun->SetPressure(820);
    sun->SetTemperature(11);
    sun->SetDeltaT(67);
    sun->SetTime("2003-10-17T12:30:30-07:00");
    sun->Update();
    vtkTable* t = sun->GetOutput();
    ASSERT_EQ(t->GetNumberOfRows(), 1);
    EXPECT_NEAR(t->GetValueByName(0, "Zenith").ToDouble(), 50.11162, 1e-5);
    EXPECT_NEAR(t->GetValueByName(0, "Azimuth").ToDouble(), 194.34024, 1e-5);
    // A day in hourly steps.
    sun->SetTime("2003-10-17T06:00:00-07:00");
    sun->SetEndTime("2003-10-17T18:00:00-07:00");
    sun->Update();
    ASSERT_EQ(sun->GetOutput()->GetNumberOfRows(), 13);
    EXPECT_EQ(sun->GetOutput()->GetValueByName(12, "Time").ToString(), "2003-10-17T18:00:00-07:00");

    // A horizontal diffuse plane under this sun and its CIE sky, seen from above, has
    // L = rho E_global / pi (E_global = E_dn sin(elevation) + E_dh).
    sun->SetEndTime(nullptr);
    sun->SetTime("2003-10-17T12:30:30-07:00");
    vtkNew<vtkImphotonRenderer> r;
    r->SetInputData(plane(-500, 500, -500, 500, "grey"));
    r->SetInputConnection(1, sun->GetOutputPort());
    r->SetMaterialsJson(R"({"grey": {"type": "diffuse", "reflectance": 0.5}})");
    r->SetCameraPosition(0, 0, 1);
    r->SetFocalPoint(0, 0, 0);
    r->SetViewUp(0, 1, 0);
    r->SetViewAngle(10);
    r->SetWidth(8);
    r->SetHeight(8);
    r->SetMethod("pt");
    r->SetPhases(8);
    r->Update();
    sun->Update();
    const double global =
        sun->GetOutput()->GetValueByName(0, "GlobalHorizontalIlluminance").ToDouble();
    const auto m = region(r->GetOutput(), 0, 8, 0, 8);
    const double exact = 0.5 * global / kPiD;
    EXPECT_LE(std::fabs(m.first - exact), 4 * m.second + 0.002 * exact)
        << m.first << " +- " << m.second << " vs " << exact;
}

TEST(VtkSun, LightsTheRendererExactlyAsTheSameEnvironmentBlockDoes) {
    // The sun input's fields and a scene's "environment" block with the same values go
    // through the same builder: the images agree bit for bit.
    vtkNew<vtkImphotonSun> sun;
    sun->SetLatitude(48.137);
    sun->SetLongitude(11.575);
    sun->SetElevation(520);
    sun->SetTime("2026-06-21T17:00:00+02:00");
    sun->SetSky("cie-intermediate");
    sun->SetTurbidity(3.5);
    auto render = [](vtkImphotonRenderer* r) {
        r->SetInputData(plane(-50, 50, -50, 50, "grey"));
        r->SetMaterialsJson(R"({"grey": {"type": "diffuse", "reflectance": 0.5}})");
        r->SetCameraPosition(0, -3, 2);
        r->SetFocalPoint(0, 0, 0);
        r->SetWidth(12);
        r->SetHeight(8);
        r->SetMethod("pt");
        r->SetPhases(2);
        r->Update();
        return r->GetOutput()->GetPointData()->GetArray("Luminance");
    };
    vtkNew<vtkImphotonRenderer> a;
    a->SetInputConnection(1, sun->GetOutputPort());
    vtkNew<vtkImphotonRenderer> b;
    b->SetSceneJson(R"({"environment": {"site": {"latitude": 48.137, "longitude": 11.575,
        "elevation": 520, "time": "2026-06-21T17:00:00+02:00"}, "sky": "cie-intermediate",
        "turbidity": 3.5}})");
    vtkDataArray* ya = render(a);
    vtkDataArray* yb = render(b);
    ASSERT_EQ(ya->GetNumberOfTuples(), 96);
    ASSERT_EQ(yb->GetNumberOfTuples(), 96);
    for (vtkIdType i = 0; i < 96; ++i) {
        ASSERT_GT(ya->GetTuple1(i), 0) << i;
        ASSERT_EQ(ya->GetTuple1(i), yb->GetTuple1(i)) << i;
    }
}

TEST(VtkRenderer, SamplesPerPixelAndLightPathsOverrideTheScene) {
    vtkNew<vtkImphotonRenderer> r;
    r->SetInputData(plane(-1, 1, -1, 1, "grey"));
    pointPlaneSetup(r);
    r->SetMaterialsJson(R"({"grey": {"type": "diffuse", "reflectance": 0.5}})");
    r->SetSceneJson(R"({"render": {"phases": 6, "samples_per_phase": 2}})");
    r->SetSamplesPerPixel(6);  // 3 phases of 2 samples, before the scene's 6 phases
    r->Update();
    EXPECT_EQ(r->GetLastPhases(), 3);
    r->SetSamplesPerPixel(-1);
    r->Update();
    EXPECT_EQ(r->GetLastPhases(), 6);

    // The light-path property means what the scene's light_paths_per_phase means: the same
    // pm image for the same count, another for another count.
    auto pm = [](int64_t property, int scene) {
        // A floor and a wall: light that bounces between them is the photon map's.
        const std::string json =
            R"({"camera": {"position": [0.5, -2, 1], "look_at": [0.5, 0.5, 0.3]},
            "materials": {"white": {"type": "diffuse", "reflectance": 0.7}},
            "objects": [{"shape": "rectangle", "corner": [0, 0, 0], "u": [1, 0, 0], "v": [0, 1, 0], "material": "white"},
                        {"shape": "rectangle", "corner": [0, 1, 0], "u": [1, 0, 0], "v": [0, 0, 1], "material": "white"}],
            "lights": [{"type": "point", "position": [0.5, 0.3, 0.8], "intensity": 10}],
            "render": {"light_paths_per_phase": )" +
            std::to_string(scene) + "}}";
        vtkNew<vtkImphotonRenderer> r;
        r->SetSceneJson(json.c_str());
        r->SetWidth(16);
        r->SetHeight(16);
        r->SetMethod("pm");
        r->SetPhases(2);
        r->SetLightPathsPerPhase(property);
        r->Update();
        vtkDataArray* y = r->GetOutput()->GetPointData()->GetArray("Luminance");
        std::vector<double> v;
        for (vtkIdType i = 0; y && i < y->GetNumberOfTuples(); ++i) v.push_back(y->GetTuple1(i));
        return v;
    };
    const auto fromScene = pm(-1, 3000), fromProperty = pm(3000, 50), other = pm(5000, 3000);
    ASSERT_EQ(fromScene.size(), 16u * 16u);
    EXPECT_EQ(fromScene, fromProperty);
    EXPECT_NE(fromScene, other);
}

TEST(VtkSun, BadTimeIsAnError) {
    vtkNew<vtkImphotonSun> sun;
    ErrorLog errors(sun);
    sun->SetTime("yesterday");
    sun->Update();
    EXPECT_NE(errors.text.find("vtkImphotonSun: "), std::string::npos) << errors.text;
    EXPECT_EQ(sun->GetOutput()->GetNumberOfRows(), 0);
}

namespace {
vtkSmartPointer<vtkImageData> constantImage(int w, int h, float value) {
    auto img = vtkSmartPointer<vtkImageData>::New();
    img->SetDimensions(w, h, 1);
    vtkNew<vtkFloatArray> y;
    y->SetName("Luminance");
    y->SetNumberOfValues(static_cast<vtkIdType>(w) * h);
    y->Fill(value);
    img->GetPointData()->AddArray(y);
    return img;
}
}  // namespace

TEST(VtkGlare, UniformFisheyeGivesPiLAndAgreesWithTheLibrary) {
    auto img = constantImage(200, 200, 100.f);
    // A bright 6x6 patch above the centre (VTK rows from the bottom).
    vtkDataArray* y = img->GetPointData()->GetArray("Luminance");
    for (int j = 120; j < 126; ++j)
        for (int i = 97; i < 103; ++i) y->SetTuple1(j * 200 + i, 50000);
    vtkNew<vtkImphotonGlare> g;
    g->SetInputData(img);
    g->Update();
    vtkTable* t = g->GetOutput(0);
    ASSERT_EQ(t->GetNumberOfRows(), 1);
    analysis::LuminanceImage lum{200, 200, std::vector<float>(200 * 200, 100.f)};
    for (int j = 120; j < 126; ++j)
        for (int i = 97; i < 103; ++i) lum.Y[static_cast<size_t>(199 - j) * 200 + i] = 50000;
    const analysis::GlareResult ref = analysis::analyseGlare(lum, {});
    EXPECT_DOUBLE_EQ(t->GetValueByName(0, "DGP").ToDouble(), ref.dgp);
    EXPECT_DOUBLE_EQ(t->GetValueByName(0, "UGR").ToDouble(), ref.ugr);
    EXPECT_DOUBLE_EQ(t->GetValueByName(0, "VeilingLuminance").ToDouble(), ref.veilingLuminanceCdM2);
    vtkTable* sources = g->GetOutput(1);
    ASSERT_EQ(sources->GetNumberOfRows(), 1);
    EXPECT_GT(sources->GetValueByName(0, "DirectionY").ToDouble(), 0);  // above the centre
    // Without the patch: E_v = pi L of a uniform hemisphere, within the pixelation.
    vtkNew<vtkImphotonGlare> g2;
    g2->SetInputData(constantImage(200, 200, 100.f));
    g2->Update();
    EXPECT_NEAR(g2->GetOutput()->GetValueByName(0, "VerticalIlluminance").ToDouble(), kPiD * 100,
                0.01 * kPiD * 100);
}

TEST(VtkContrast, BoxesGiveWeberMichelsonAndRatio) {
    auto img = constantImage(40, 30, 10.f);
    vtkDataArray* y = img->GetPointData()->GetArray("Luminance");
    for (int j = 10; j <= 14; ++j)
        for (int i = 15; i <= 19; ++i) y->SetTuple1(j * 40 + i, 50);
    vtkNew<vtkImphotonContrast> c;
    c->SetInputData(img);
    c->SetTargetBox(15, 19, 10, 14);
    c->SetBackgroundBox(5, 29, 0, 24);
    c->SetPixelSolidAngle(1e-6);
    c->Update();
    vtkTable* t = c->GetOutput();
    ASSERT_EQ(t->GetNumberOfRows(), 1);
    EXPECT_DOUBLE_EQ(t->GetValueByName(0, "TargetLuminance").ToDouble(), 50);
    EXPECT_DOUBLE_EQ(t->GetValueByName(0, "BackgroundLuminance").ToDouble(), 10);
    EXPECT_DOUBLE_EQ(t->GetValueByName(0, "Weber").ToDouble(), 4);
    EXPECT_DOUBLE_EQ(t->GetValueByName(0, "Ratio").ToDouble(), 5);
    EXPECT_DOUBLE_EQ(t->GetValueByName(0, "Michelson").ToDouble(), 40.0 / 60.0);
    EXPECT_EQ(t->GetValueByName(0, "TargetPixels").ToInt(), 25);
    EXPECT_EQ(t->GetValueByName(0, "BackgroundPixels").ToInt(), 25 * 25 - 25);
    // No target at all: an error, an empty table.
    vtkNew<vtkImphotonContrast> bad;
    ErrorLog errors(bad);
    bad->SetInputData(img);
    bad->Update();
    EXPECT_NE(errors.text.find("vtkImphotonContrast: no target: the image has no point array "
                               "'Target' and TargetBox is not set"),
              std::string::npos)
        << errors.text;
    EXPECT_EQ(bad->GetOutput()->GetNumberOfRows(), 0);
}

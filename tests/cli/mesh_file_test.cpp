// Mesh files through VTK's readers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "imphoton/core/error.h"
#include "imphoton/scenefile/scene_file.h"
#include "meshio/polydata_mesh.h"
#include "meshio/vtk_mesh_reader.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

using namespace imphoton;
namespace fs = std::filesystem;

TEST(MeshFile, ObjQuadsAreTriangulated) {
    const fs::path dir = fs::temp_directory_path() / "imphoton_mesh_test";
    fs::create_directories(dir);
    std::ofstream(dir / "quad.obj")
        << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
           "f 1/1 2/2 3/3 4/4\n";
    const MeshD m = vtkio::readMesh((dir / "quad.obj").string());
    EXPECT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.positions.size(), 4u);
    // Used from a scene file, with scale and translate.
    std::ofstream(dir / "scene.json") << R"({"camera": {"position": [0,-3,1], "look_at": [0,0,0]},
        "materials": {"w": {"type": "diffuse", "reflectance": 0.5}},
        "objects": [{"mesh": "quad.obj", "material": "w", "scale": 2, "translate": [0, 0, 1]}]})";
    const auto sf = scenefile::loadSceneFile((dir / "scene.json").string(), vtkio::readMesh);
    ASSERT_EQ(sf.scene.objects.size(), 1u);
    double maxX = 0, z = 0;
    for (const auto& p : sf.scene.objects[0].mesh.positions) maxX = std::max(maxX, p.x), z = p.z;
    EXPECT_EQ(maxX, 2.0);
    EXPECT_EQ(z, 1.0);
    fs::remove_all(dir);
}

TEST(MeshFile, UnsupportedFormatAndGarbage) {
    const fs::path dir = fs::temp_directory_path() / "imphoton_mesh_test2";
    fs::create_directories(dir);
    std::ofstream(dir / "x.dwg") << "nothing";
    try {
        vtkio::readMesh((dir / "x.dwg").string());
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  (dir / "x.dwg").string() +
                      ": unsupported mesh format '.dwg' (expected .obj, .stl, .ply or .vtp)");
    }
    std::ofstream(dir / "bad.stl") << "this is not an stl file";
    EXPECT_THROW(vtkio::readMesh((dir / "bad.stl").string()), InputError);
    fs::remove_all(dir);
}

TEST(MeshFile, AsciiStl) {
    const fs::path dir = fs::temp_directory_path() / "imphoton_mesh_test3";
    fs::create_directories(dir);
    std::ofstream(dir / "tri.stl")
        << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
           "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    const MeshD m = vtkio::readMesh((dir / "tri.stl").string());
    EXPECT_EQ(m.triangles.size(), 1u);
    fs::remove_all(dir);
}

TEST(PolyDataMesh, RoundTripKeepsPointsTrianglesNormalsAndUvs) {
    MeshD m = makeRectangle({0, 0, 0}, {2, 0, 0}, {0, 1, 0});
    m.normals.assign(m.positions.size(), Vec3{0, 0, 1});
    const auto pd = vtkio::meshToPolyData(m);
    const vtkio::TriangulatedPolyData back = vtkio::triangulatePolyData(pd, "round trip");
    ASSERT_EQ(back.mesh.positions.size(), m.positions.size());
    ASSERT_EQ(back.mesh.triangles, m.triangles);
    for (size_t i = 0; i < m.positions.size(); ++i) {
        EXPECT_EQ(back.mesh.positions[i].x, m.positions[i].x);
        EXPECT_EQ(back.mesh.positions[i].y, m.positions[i].y);
        EXPECT_EQ(back.mesh.uvs[i].x, m.uvs[i].x);
        EXPECT_EQ(back.mesh.normals[i].z, 1.f);
    }
    EXPECT_EQ(back.cellOfTriangle, (std::vector<vtkIdType>{0, 1}));
}

TEST(PolyDataMesh, StripTrianglesKeepOneOrientationAndMapToTheirCell) {
    // A strip of four triangles over the unit squares of z = 0, after one vertex cell: every
    // triangle's normal must point the same way (+z), and all map to cell 1.
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    for (int i = 0; i < 3; ++i) {
        pts->InsertNextPoint(i, 0, 0);
        pts->InsertNextPoint(i, 1, 0);
    }
    pd->SetPoints(pts);
    vtkNew<vtkCellArray> verts, strips;
    const vtkIdType v0 = 0;
    verts->InsertNextCell(1, &v0);
    const vtkIdType strip[6] = {0, 1, 2, 3, 4, 5};
    strips->InsertNextCell(6, strip);
    pd->SetVerts(verts);
    pd->SetStrips(strips);
    const vtkio::TriangulatedPolyData t = vtkio::triangulatePolyData(pd, "strip");
    ASSERT_EQ(t.mesh.triangles.size(), 4u);
    EXPECT_EQ(t.skippedCells, 1);
    for (size_t k = 0; k < 4; ++k) {
        const auto& tri = t.mesh.triangles[k];
        const Vec3d a = t.mesh.positions[tri[0]], b = t.mesh.positions[tri[1]],
                    c = t.mesh.positions[tri[2]];
        EXPECT_LT(cross(b - a, c - a).z, 0) << "triangle " << k;  // as the first: 0, 1, 2
        EXPECT_EQ(t.cellOfTriangle[k], 1);
    }
}

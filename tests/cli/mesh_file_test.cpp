// Mesh files through VTK's readers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "imphoton/core/error.h"
#include "imphoton/io/scene_json.h"
#include "meshio/vtk_mesh_reader.h"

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
    const auto sf = io::loadSceneFile((dir / "scene.json").string(), vtkio::readMesh);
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

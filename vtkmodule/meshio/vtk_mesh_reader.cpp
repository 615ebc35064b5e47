#include "meshio/vtk_mesh_reader.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <filesystem>

#include "imphoton/core/error.h"

namespace imphoton::vtkio {

namespace {

template <class Reader>
vtkSmartPointer<vtkPolyData> readWith(const std::string& path) {
    vtkNew<Reader> r;
    r->SetFileName(path.c_str());
    r->Update();
    return r->GetOutput();
}

}  // namespace

MeshD readMesh(const std::string& path) {
    if (!std::filesystem::exists(path)) throw InputError(path + ": file not found");
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    vtkSmartPointer<vtkPolyData> pd;
    if (ext == ".obj")
        pd = readWith<vtkOBJReader>(path);
    else if (ext == ".stl")
        pd = readWith<vtkSTLReader>(path);
    else if (ext == ".ply")
        pd = readWith<vtkPLYReader>(path);
    else if (ext == ".vtp")
        pd = readWith<vtkXMLPolyDataReader>(path);
    else
        throw InputError(path + ": unsupported mesh format '" + ext +
                         "' (expected .obj, .stl, .ply or .vtp)");
    if (!pd || pd->GetNumberOfPoints() == 0) throw InputError(path + ": no geometry could be read");

    // Polygons and strips become triangles; lines and vertices are not surfaces.
    vtkNew<vtkTriangleFilter> tri;
    tri->SetInputData(pd);
    tri->PassLinesOff();
    tri->PassVertsOff();
    tri->Update();
    vtkPolyData* t = tri->GetOutput();

    MeshD m;
    const vtkIdType np = t->GetNumberOfPoints();
    m.positions.resize(static_cast<size_t>(np));
    for (vtkIdType i = 0; i < np; ++i) {
        double p[3];
        t->GetPoint(i, p);
        m.positions[static_cast<size_t>(i)] = {p[0], p[1], p[2]};
    }
    if (vtkDataArray* n = t->GetPointData()->GetNormals(); n && n->GetNumberOfComponents() == 3) {
        m.normals.resize(static_cast<size_t>(np));
        for (vtkIdType i = 0; i < np; ++i) {
            double v[3];
            n->GetTuple(i, v);
            m.normals[static_cast<size_t>(i)] = {static_cast<float>(v[0]), static_cast<float>(v[1]),
                                                 static_cast<float>(v[2])};
        }
    }
    if (vtkDataArray* tc = t->GetPointData()->GetTCoords();
        tc && tc->GetNumberOfComponents() >= 2) {
        m.uvs.resize(static_cast<size_t>(np));
        for (vtkIdType i = 0; i < np; ++i) {
            double v[3] = {0, 0, 0};
            tc->GetTuple(i, v);
            m.uvs[static_cast<size_t>(i)] = {static_cast<float>(v[0]), static_cast<float>(v[1])};
        }
    }
    vtkCellArray* polys = t->GetPolys();
    vtkIdType npts;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(npts, ids);) {
        if (npts != 3) continue;
        m.triangles.push_back({static_cast<uint32_t>(ids[0]), static_cast<uint32_t>(ids[1]),
                               static_cast<uint32_t>(ids[2])});
    }
    if (m.triangles.empty()) throw InputError(path + ": contains no surface triangles");
    return m;
}

}  // namespace imphoton::vtkio

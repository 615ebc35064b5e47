#include "scene_assembly.h"

#include <vtkAbstractArray.h>
#include <vtkCellData.h>
#include <vtkCompositeDataIterator.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkFieldData.h>
#include <vtkGeometryFilter.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "imphoton/core/error.h"
#include "imphoton/io/text_file.h"
#include "meshio/polydata_mesh.h"
#include "meshio/vtk_mesh_reader.h"

namespace imphoton::vtkfilters {

namespace {

const std::string kWho = "vtkImphotonRenderer: ";

// MaterialsJson's materials by their position (numeric material ids), when given as an array.
struct MaterialTable {
    std::vector<std::string> idNames;
};

std::string numberText(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

struct Block {
    vtkSmartPointer<vtkPolyData> pd;
    std::string label;
};

vtkSmartPointer<vtkPolyData> asPolyData(vtkDataObject* d) {
    if (auto* pd = vtkPolyData::SafeDownCast(d)) return pd;
    auto* ds = vtkDataSet::SafeDownCast(d);
    if (!ds) return nullptr;
    // Volumes and grids: their outer surface.
    vtkNew<vtkGeometryFilter> surface;
    surface->SetInputData(ds);
    surface->Update();
    return surface->GetOutput();
}

// The input's non-empty blocks. When there are none, `*empty` says why (an error unless the
// scene file brings objects of its own).
std::vector<Block> collectBlocks(vtkDataObject* input, vtkFieldData** rootFields,
                                 std::string* empty) {
    std::vector<Block> blocks;
    *rootFields = input ? input->GetFieldData() : nullptr;
    if (!input) {
        *empty = kWho + "no input geometry";
        return blocks;
    }
    if (auto* cd = vtkCompositeDataSet::SafeDownCast(input)) {
        vtkSmartPointer<vtkCompositeDataIterator> it;
        it.TakeReference(cd->NewIterator());
        int emptyBlocks = 0;
        for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
            std::string label = "input block " + std::to_string(it->GetCurrentFlatIndex());
            if (it->HasCurrentMetaData() &&
                it->GetCurrentMetaData()->Has(vtkCompositeDataSet::NAME()))
                label += std::string(" ('") +
                         it->GetCurrentMetaData()->Get(vtkCompositeDataSet::NAME()) + "')";
            auto pd = asPolyData(it->GetCurrentDataObject());
            if (!pd) throw InputError(kWho + label + ": is not a dataset");
            if (pd->GetNumberOfPoints() == 0) {
                ++emptyBlocks;  // empty blocks are common in multiblock data: skipped
                continue;
            }
            blocks.push_back({pd, label});
        }
        if (blocks.empty())
            *empty = kWho + "the input has no geometry (" + std::to_string(emptyBlocks) +
                     " empty blocks)";
        return blocks;
    }
    auto pd = asPolyData(input);
    if (!pd)
        throw InputError(kWho + "the input is a " + input->GetClassName() +
                         ", expected vtkPolyData, another dataset or a composite dataset");
    if (pd->GetNumberOfPoints() == 0)
        *empty = kWho + "input: the dataset is empty (no points)";
    else
        blocks.push_back({pd, "input"});
    return blocks;
}

// The material of every triangle of a block, as an index into the scene's materials.
std::vector<uint32_t> triangleMaterials(const Block& b, const vtkio::TriangulatedPolyData& t,
                                        vtkFieldData* rootFields, const RendererProperties& p,
                                        const MaterialTable& table,
                                        const std::map<std::string, uint32_t>& index) {
    const std::string& name = p.materialArray;
    auto byName = [&](const std::string& m, const std::string& where) -> uint32_t {
        const auto it = index.find(m);
        if (it != index.end()) return it->second;
        std::string known;
        for (const auto& [k, v] : index) known += (known.empty() ? "" : ", ") + k;
        throw InputError(kWho + b.label + ": " + where + "unknown material '" + m + "' (known: " +
                         (known.empty() ? "none: set MaterialsJson or a scene file" : known) + ")");
    };
    auto byId = [&](double id, const std::string& where) -> uint32_t {
        if (table.idNames.empty())
            throw InputError(kWho + b.label + ": array '" + name +
                             "' holds numbers: material ids need MaterialsJson as an array of "
                             "materials (the id is the position)");
        if (!(id >= 0 && id < static_cast<double>(table.idNames.size())) || id != std::floor(id))
            throw InputError(kWho + b.label + ": " + where + "material id " + numberText(id) +
                             " is not an index into MaterialsJson (" +
                             std::to_string(table.idNames.size()) + " materials)");
        return byName(table.idNames[static_cast<size_t>(id)], where);
    };
    auto single = [&](vtkAbstractArray* a) -> uint32_t {
        if (a->GetNumberOfTuples() == 0)
            throw InputError(kWho + b.label + ": field-data array '" + name + "' is empty");
        if (auto* s = vtkStringArray::SafeDownCast(a)) return byName(s->GetValue(0), "");
        if (auto* d = vtkDataArray::SafeDownCast(a)) return byId(d->GetTuple1(0), "");
        throw InputError(kWho + b.label + ": array '" + name + "' must hold strings or numbers");
    };
    std::vector<uint32_t> mats(t.mesh.triangles.size());
    if (vtkAbstractArray* cells = b.pd->GetCellData()->GetAbstractArray(name.c_str())) {
        auto* s = vtkStringArray::SafeDownCast(cells);
        auto* d = vtkDataArray::SafeDownCast(cells);
        if (!s && !d)
            throw InputError(kWho + b.label + ": array '" + name +
                             "' must hold strings or numbers");
        std::map<vtkIdType, uint32_t> memo;
        for (size_t i = 0; i < mats.size(); ++i) {
            const vtkIdType c = t.cellOfTriangle[i];
            auto it = memo.find(c);
            if (it == memo.end()) {
                const std::string where = "cell " + std::to_string(c) + ": ";
                const uint32_t m = s ? byName(s->GetValue(c), where) : byId(d->GetTuple1(c), where);
                it = memo.emplace(c, m).first;
            }
            mats[i] = it->second;
        }
        return mats;
    }
    uint32_t m;
    if (vtkAbstractArray* f = b.pd->GetFieldData()->GetAbstractArray(name.c_str()))
        m = single(f);
    else if (vtkAbstractArray* r =
                 rootFields ? rootFields->GetAbstractArray(name.c_str()) : nullptr)
        m = single(r);
    else if (!p.defaultMaterial.empty())
        m = byName(p.defaultMaterial, "DefaultMaterial: ");
    else
        throw InputError(kWho + b.label +
                         ": no material: give it a field-data or cell-data array '" + name +
                         "' (material names, or ids into MaterialsJson), or set DefaultMaterial");
    std::fill(mats.begin(), mats.end(), m);
    return mats;
}

// The triangles of one material, with only the vertices they use.
MeshD subMesh(const MeshD& m, const std::vector<uint32_t>& mats, uint32_t which) {
    MeshD out;
    std::vector<int64_t> remap(m.positions.size(), -1);
    for (size_t i = 0; i < m.triangles.size(); ++i) {
        if (mats[i] != which) continue;
        std::array<uint32_t, 3> tri;
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = m.triangles[i][k];
            if (remap[v] < 0) {
                remap[v] = static_cast<int64_t>(out.positions.size());
                out.positions.push_back(m.positions[v]);
                if (!m.normals.empty()) out.normals.push_back(m.normals[v]);
                if (!m.uvs.empty()) out.uvs.push_back(m.uvs[v]);
            }
            tri[k] = static_cast<uint32_t>(remap[v]);
        }
        out.triangles.push_back(tri);
    }
    return out;
}

}  // namespace

AssembledScene assembleScene(const RendererProperties& p, vtkDataObject* input, bool loadGeometry) {
    AssembledScene out;
    std::string text, baseDir = ".";
    if (!p.sceneFile.empty()) {
        if (!p.sceneJson.empty())
            throw InputError(kWho + "give SceneFileName or SceneJson, not both");
        text = io::readTextFile(p.sceneFile, "scene file");
        const auto dir = std::filesystem::path(p.sceneFile).parent_path();
        if (!dir.empty()) baseDir = dir.string();
        out.label = p.sceneFile;
    } else if (!p.sceneJson.empty()) {
        text = p.sceneJson;
        out.label = "vtkImphotonRenderer SceneJson";
    } else {
        out.label = "vtkImphotonRenderer";
    }

    scenefile::SceneBuilder b(out.label);
    scenefile::ReadOptions read;
    // Image size only: the camera (or the HUD, whose eye is the camera) decides it; the rest
    // would read meshes, textures and environment maps and build a sky for nothing.
    read.sizeOnly = !loadGeometry;
    read.cameraOptional = true;
    if (loadGeometry) read.environment = p.environment;
    if (!text.empty()) {
        const scenefile::MeshLoader loader = [](const std::string& path) {
            return vtkio::readMesh(path);
        };
        scenefile::readScene(text, baseDir, loadGeometry ? loader : scenefile::MeshLoader{}, b,
                             read);
    } else if (read.environment) {
        b.setEnvironment(*read.environment);
    }

    MaterialTable table;
    if (loadGeometry) {
        if (!p.materialsJson.empty()) {
            const scenefile::MaterialList list = scenefile::readMaterialList(
                p.materialsJson, kWho + "MaterialsJson", out.label, baseDir);
            for (const Material& m : list.materials) {
                if (list.byPosition) table.idNames.push_back(m.name);
                b.setMaterial(m);
            }
        }
        for (const auto& l : p.pointLights) {
            LightDesc d;
            d.type = LightDesc::Type::Point;
            d.position = {l[0], l[1], l[2]};
            d.intensity = Rgb(static_cast<float>(l[3]));
            b.addLight(d);
        }
        if (p.skyLuminance > 0) {
            LightDesc d;
            d.type = LightDesc::Type::UniformSky;
            d.luminance = Rgb(static_cast<float>(p.skyLuminance));
            b.addLight(d);
        }
    }
    if (p.cameraOverridesScene || (!b.hasCamera() && !b.hasHud())) {
        if (b.hasHud())
            throw InputError(kWho +
                             "a HUD scene's camera is the driver's eye: do not set a vtkCamera");
        b.setCamera(p.camera);
    }
    out.file = b.finish(false);
    scenefile::SceneFile& sf = out.file;
    if (p.width > 0) sf.scene.camera.width = p.width;
    if (p.height > 0) sf.scene.camera.height = p.height;
    applyOverrides(p.render, &sf.render);
    if (!loadGeometry) return out;

    std::map<std::string, uint32_t> index;
    for (size_t i = 0; i < sf.scene.materials.size(); ++i)
        index[sf.scene.materials[i].name] = static_cast<uint32_t>(i);
    vtkFieldData* rootFields = nullptr;
    std::string empty;
    const std::vector<Block> blocks = collectBlocks(input, &rootFields, &empty);
    // No input geometry is fine when the scene file has objects (a HUD, a room).
    if (blocks.empty() && sf.scene.objects.empty()) throw InputError(empty);
    for (const Block& b : blocks) {
        vtkio::TriangulatedPolyData t = vtkio::triangulatePolyData(b.pd, kWho + b.label);
        const std::vector<uint32_t> mats = triangleMaterials(b, t, rootFields, p, table, index);
        out.inputTriangles += t.mesh.triangles.size();
        std::vector<uint32_t> used(mats.begin(), mats.end());
        std::sort(used.begin(), used.end());
        used.erase(std::unique(used.begin(), used.end()), used.end());
        for (uint32_t m : used) {
            ObjectDesc o;
            o.name = kWho + b.label + " material '" + sf.scene.materials[m].name + "'";
            o.kind = ObjectDesc::Kind::Mesh;
            o.material = m;
            // One material: the mesh as triangulated, exactly as the CLI reads a mesh file.
            o.mesh = used.size() == 1 ? std::move(t.mesh) : subMesh(t.mesh, mats, m);
            sf.scene.objects.push_back(std::move(o));
        }
    }
    return out;
}

}  // namespace imphoton::vtkfilters

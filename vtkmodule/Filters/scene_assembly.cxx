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
#include <nlohmann/json.hpp>

#include "imphoton/core/error.h"
#include "imphoton/io/text_file.h"
#include "meshio/polydata_mesh.h"
#include "meshio/vtk_mesh_reader.h"

namespace imphoton::vtkfilters {

namespace {

using json = nlohmann::json;
const std::string kWho = "vtkImphotonRenderer: ";

json parseProperty(const std::string& text, const std::string& property) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(kWho + property + ": not valid JSON (" + e.what() + ")");
    }
}

// MaterialsJson: an object of named materials (as the scene file's "materials"), or an array
// of materials each with a "name" — then numeric material ids index that array.
struct MaterialTable {
    json byName = json::object();
    std::vector<std::string> idNames;
};

MaterialTable parseMaterials(const std::string& text) {
    MaterialTable t;
    if (text.empty()) return t;
    const json j = parseProperty(text, "MaterialsJson");
    if (j.is_object()) {
        t.byName = j;
    } else if (j.is_array()) {
        for (size_t i = 0; i < j.size(); ++i) {
            if (!j[i].is_object() || !j[i].contains("name") || !j[i]["name"].is_string())
                throw InputError(kWho + "MaterialsJson[" + std::to_string(i) +
                                 "]: must be a material object with a string 'name'");
            json m = j[i];
            const std::string name = m["name"].get<std::string>();
            m.erase("name");
            t.idNames.push_back(name);
            t.byName[name] = m;
        }
    } else {
        throw InputError(kWho +
                         "MaterialsJson: must be an object of named materials or an array of "
                         "materials with a 'name' each");
    }
    return t;
}

std::string numberText(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
}

json cameraJson(const CameraDesc& c) {
    return {{"type", c.type == CameraType::Fisheye ? "fisheye" : "perspective"},
            {"position", {c.position.x, c.position.y, c.position.z}},
            {"look_at", {c.lookAt.x, c.lookAt.y, c.lookAt.z}},
            {"up", {c.up.x, c.up.y, c.up.z}},
            {"fov_deg", c.fovDeg},
            {"width", c.width},
            {"height", c.height}};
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
    std::string text = "{}", baseDir = ".";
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
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        throw InputError(out.label + ": not valid JSON (" + e.what() + ")");
    }
    if (!doc.is_object()) throw InputError(out.label + ": must be a JSON object");

    const MaterialTable table = parseMaterials(p.materialsJson);
    if (!table.byName.empty()) {
        if (!doc.contains("materials")) doc["materials"] = json::object();
        for (auto it = table.byName.begin(); it != table.byName.end(); ++it)
            doc["materials"][it.key()] = it.value();
    }
    if (!p.pointLights.empty() || p.skyLuminance > 0) {
        if (!doc.contains("lights")) doc["lights"] = json::array();
        for (const auto& l : p.pointLights)
            doc["lights"].push_back(
                {{"type", "point"}, {"position", {l[0], l[1], l[2]}}, {"intensity", l[3]}});
        if (p.skyLuminance > 0)
            doc["lights"].push_back({{"type", "sky"}, {"luminance", p.skyLuminance}});
    }
    if (!p.environmentJson.empty())
        doc["environment"] = parseProperty(p.environmentJson, "the sun input's Environment");
    if (p.cameraOverridesScene || (!doc.contains("camera") && !doc.contains("hud"))) {
        if (doc.contains("hud"))
            throw InputError(kWho +
                             "a HUD scene's camera is the driver's eye: do not set a vtkCamera");
        doc["camera"] = cameraJson(p.camera);
    }

    scenefile::MeshLoader loader;
    if (loadGeometry) {
        loader = [](const std::string& path) { return vtkio::readMesh(path); };
    } else {
        // Image size only: the camera (or the HUD, whose eye is the camera) decides it; the
        // rest would read meshes, textures and environment maps and build a sky for nothing.
        json sizeOnly = json::object();
        for (const char* key : {"camera", "hud"})
            if (doc.contains(key)) sizeOnly[key] = doc[key];
        doc = std::move(sizeOnly);
    }
    out.file = scenefile::parseScene(doc.dump(), out.label, baseDir, loader, false);
    scenefile::SceneFile& sf = out.file;
    if (p.width > 0) sf.scene.camera.width = p.width;
    if (p.height > 0) sf.scene.camera.height = p.height;
    RenderSettings& s = sf.render;
    if (!p.method.empty()) s.method = p.method;
    if (p.timeS >= 0) s.timeS = p.timeS;
    if (p.targetError >= 0) s.targetError = p.targetError;
    if (p.phases >= 0) s.phases = p.phases;
    if (p.samplesPerPhase > 0) s.samplesPerPhase = p.samplesPerPhase;
    if (p.seed >= 0) s.seed = static_cast<uint64_t>(p.seed);
    if (p.threads > 0) s.threads = p.threads;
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

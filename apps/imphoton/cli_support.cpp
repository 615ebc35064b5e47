// Helpers shared by the subcommands: JSON output and the mesh reader of this build.
#include "commands.h"

#include <cstdio>
#include <fstream>

#ifdef IMPHOTON_HAVE_VTK
#include "meshio/vtk_mesh_reader.h"
#endif

namespace imphoton::cli {

void emitJson(const std::string& json, const std::string& path) {
    std::fputs(json.c_str(), stdout);
    if (path.empty()) return;
    std::ofstream f(path);
    if (!f) throw std::runtime_error(path + ": cannot write");
    f << json;
}

scenefile::MeshLoader meshLoader() {
#ifdef IMPHOTON_HAVE_VTK
    return [](const std::string& path) { return vtkio::readMesh(path); };
#else
    return {};
#endif
}

}  // namespace imphoton::cli

// Helpers shared by the subcommands: JSON output, the methods and the mesh reader of this build.
#include "commands.h"

#include <cstdio>
#include <fstream>

#include "imphoton/integrators/method_registry.h"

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

std::string methodHelp() {
    std::string h = "Integrator: auto (default)";
    const auto& all = methods();
    for (size_t i = 0; i < all.size(); ++i)
        h += std::string(i + 1 == all.size() ? " or " : ", ") + std::string(all[i]->name) + " (" +
             std::string(all[i]->description) + ")";
    return h;
}

std::vector<std::string> methodChoices() {
    return methodNames(true);
}

scenefile::MeshLoader meshLoader() {
#ifdef IMPHOTON_HAVE_VTK
    return [](const std::string& path) { return vtkio::readMesh(path); };
#else
    return {};
#endif
}

}  // namespace imphoton::cli

#include "commands.h"

#ifdef IMPHOTON_HAVE_VTK
#include "meshio/vtk_mesh_reader.h"
#endif

namespace imphoton::cli {

io::MeshLoader meshLoader() {
#ifdef IMPHOTON_HAVE_VTK
    return [](const std::string& path) { return vtkio::readMesh(path); };
#else
    return {};
#endif
}

}  // namespace imphoton::cli

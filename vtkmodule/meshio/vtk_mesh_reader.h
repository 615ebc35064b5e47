#pragma once
// Mesh files (OBJ, STL, PLY, VTP) through VTK's readers, triangulated, as plain arrays.
#include <string>

#include "imphoton/geometry/shapes.h"

namespace imphoton::vtkio {

/// Throws InputError naming the file for unreadable or unsupported files.
MeshD readMesh(const std::string& path);

}  // namespace imphoton::vtkio

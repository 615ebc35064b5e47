# The VTK layer. For now: mesh files through VTK's readers, handed to libimphoton as plain
# arrays (libimphoton itself never includes a VTK header). The VTK module with filters,
# Python wrapping and the ParaView plugin grows here.
add_library(imphoton_vtk_meshio STATIC meshio/vtk_mesh_reader.cpp)
add_library(imphoton::vtk_meshio ALIAS imphoton_vtk_meshio)
target_include_directories(imphoton_vtk_meshio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_vtk_meshio
  PUBLIC imphoton_core
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML
          imphoton_warnings)
vtk_module_autoinit(TARGETS imphoton_vtk_meshio
  MODULES VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML)

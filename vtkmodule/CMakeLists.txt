# The VTK layer. For now: mesh files through VTK's readers, handed to libimphoton as plain
# arrays (libimphoton itself never includes a VTK header). The VTK module with filters,
# Python wrapping and the ParaView plugin grows here.
add_library(imphoton_vtk_meshio STATIC meshio/vtk_mesh_reader.cpp meshio/polydata_mesh.cpp)
add_library(imphoton::vtk_meshio ALIAS imphoton_vtk_meshio)
target_include_directories(imphoton_vtk_meshio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_vtk_meshio
  PUBLIC imphoton_core VTK::CommonCore VTK::CommonDataModel
  PRIVATE VTK::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML
          imphoton_warnings)
set_target_properties(imphoton_vtk_meshio PROPERTIES POSITION_INDEPENDENT_CODE ON)
vtk_module_autoinit(TARGETS imphoton_vtk_meshio
  MODULES VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry VTK::IOPLY VTK::IOXML)

# The VTK module Imphoton::ImphotonFilters (filters for VTK pipelines), built as a shared library
# with its Python wrapping (package "imphoton").
vtk_module_scan(
  MODULE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module
  REQUEST_MODULES Imphoton::ImphotonFilters
  PROVIDES_MODULES imphoton_vtk_modules
  ENABLE_TESTS OFF)
include(GNUInstallDirs)
# Python wrapping loads the module as a shared library.
set(BUILD_SHARED_LIBS ON)
vtk_module_build(
  MODULES ${imphoton_vtk_modules}
  INSTALL_EXPORT ImphotonFilters
  PACKAGE imphoton
  INSTALL_HEADERS OFF
  LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME_DESTINATION ${CMAKE_INSTALL_BINDIR}
  CMAKE_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imphoton
  ENABLE_WRAPPING ON
  TEST_DIRECTORY_NAME NONE)

# Python: `from imphoton import vtkImphotonRenderer` with Debian's /usr/bin/python3, from the
# build tree (PYTHONPATH=<build>/${IMPHOTON_PYTHON_DESTINATION}) or an install. Debian's
# python3 searches dist-packages, not site-packages.
set(IMPHOTON_PYTHON_DESTINATION
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
set(IMPHOTON_PYTHON_DESTINATION ${IMPHOTON_PYTHON_DESTINATION} PARENT_SCOPE)
vtk_module_wrap_python(
  MODULES ${imphoton_vtk_modules}
  TARGET imphoton_python
  PYTHON_PACKAGE imphoton
  MODULE_DESTINATION ${IMPHOTON_PYTHON_DESTINATION}
  LIBRARY_DESTINATION ${CMAKE_INSTALL_LIBDIR}
  CMAKE_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/imphoton
  INSTALL_HEADERS OFF
  BUILD_STATIC OFF)
# VTK 9.1 wants the package's __init__.py written by the project (its vtk_module_wrap_python
# needs PYTHON_PACKAGE and writes none).
configure_file(python/__init__.py
  ${CMAKE_BINARY_DIR}/${IMPHOTON_PYTHON_DESTINATION}/imphoton/__init__.py COPYONLY)
install(FILES python/__init__.py DESTINATION ${IMPHOTON_PYTHON_DESTINATION}/imphoton)

# The ParaView plugin (ParaView is found in the top-level CMakeLists).
if (IMPHOTON_PARAVIEW_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES ${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin
    PROVIDES_PLUGINS imphoton_plugins
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  paraview_plugin_build(
    PLUGINS ${imphoton_plugins}
    LIBRARY_SUBDIRECTORY paraview-plugins
    AUTOLOAD ImphotonPlugin)
  set(IMPHOTON_PLUGIN_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-plugins/ImphotonPlugin
      PARENT_SCOPE)
endif ()

# The imphoton VTK module: one source for the VTK build (C++ and Python) and the ParaView
# plugin. Public headers hold VTK types only; libimphoton stays behind the .cxx files.
set(classes
  vtkImphotonRenderer
  vtkImphotonSun
  vtkImphotonGlare
  vtkImphotonContrast
  vtkImphotonStudy)
vtk_module_add_module(Imphoton::ImphotonFilters
  CLASSES ${classes}
  SOURCES scene_assembly.cxx image_input.cxx environment_fields.cxx
  PRIVATE_HEADERS scene_assembly.h image_input.h table_output.h environment_fields.h)
vtk_module_link(Imphoton::ImphotonFilters
  PRIVATE imphoton_study imphoton_scenefile imphoton_io imphoton_hud imphoton_sky imphoton_analysis imphoton_core
          imphoton_vtk_meshio)

# libimphoton, one static library per layer. Each layer's headers are reached only through its
# own include folder (build/include/<layer>: links to its headers), and a layer links only
# the layers below it, so that a file including a header of a layer above it — or of a layer
# beside it that it does not depend on — does not compile (docs/architecture.md, "Layers").
set(CMAKE_UNITY_BUILD ${IMPHOTON_UNITY})  # the top-level CMakeLists.txt says why
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
set(IMPHOTON_LAYER_INCLUDE_ROOT ${CMAKE_BINARY_DIR}/include)

# imphoton_layer(TARGET FOLDERS folder... SOURCES file... [PUBLIC dep...] [PRIVATE dep...]):
# a static library of the sources, whose include folder holds links to the headers directly in
# `folders` (not in their subfolders: integrators/cpim is a layer of its own).
function(imphoton_layer target)
  cmake_parse_arguments(L "" "" "FOLDERS;SOURCES;PUBLIC;PRIVATE" ${ARGN})
  set(root ${IMPHOTON_LAYER_INCLUDE_ROOT}/${target})
  file(REMOVE_RECURSE ${root})
  foreach (folder ${L_FOLDERS})
    file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/imphoton/${folder}/*.h)
    file(MAKE_DIRECTORY ${root}/imphoton/${folder})
    foreach (h ${headers})
      get_filename_component(name ${h} NAME)
      file(CREATE_LINK ${h} ${root}/imphoton/${folder}/${name} SYMBOLIC)
    endforeach ()
  endforeach ()
  add_library(${target} STATIC ${L_SOURCES})
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
  target_link_libraries(${target} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE} imphoton_warnings)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# The renderer (no file formats, no VTK), bottom up.
imphoton_layer(imphoton_base FOLDERS core
  SOURCES imphoton/core/distribution.cpp imphoton/core/student_t.cpp imphoton/core/process_team.cpp)
imphoton_layer(imphoton_geometry FOLDERS geometry
  SOURCES imphoton/geometry/shapes.cpp imphoton/geometry/embree_scene.cpp
  PUBLIC imphoton_base PRIVATE embree)
imphoton_layer(imphoton_materials FOLDERS materials
  SOURCES imphoton/materials/material.cpp PUBLIC imphoton_base)
imphoton_layer(imphoton_polarization FOLDERS polarization
  SOURCES imphoton/polarization/mueller.cpp PUBLIC imphoton_base)
imphoton_layer(imphoton_lights FOLDERS lights
  SOURCES imphoton/lights/area.cpp imphoton/lights/envmap.cpp
    imphoton/lights/intensity_distribution.cpp imphoton/lights/luminaire.cpp
    imphoton/lights/emission.cpp imphoton/lights/light_selector.cpp
  PUBLIC imphoton_geometry imphoton_materials)
imphoton_layer(imphoton_scene FOLDERS scene
  SOURCES imphoton/scene/camera.cpp imphoton/scene/description.cpp imphoton/scene/scene.cpp
  PUBLIC imphoton_lights imphoton_geometry imphoton_materials)
imphoton_layer(imphoton_maps FOLDERS maps
  SOURCES imphoton/maps/hash_grid.cpp imphoton/maps/imphoton_map.cpp PUBLIC imphoton_base)
# What the methods share, and the path tracer and the photon mapper.
imphoton_layer(imphoton_integrators FOLDERS integrators
  SOURCES imphoton/integrators/direct_lighting.cpp imphoton/integrators/integrator.cpp
    imphoton/integrators/path_tracer.cpp imphoton/integrators/polarized_chain.cpp
    imphoton/integrators/photon_common.cpp imphoton/integrators/photon_mapper.cpp
    imphoton/integrators/quarter_split.cpp imphoton/integrators/window_chain.cpp
  PUBLIC imphoton_scene imphoton_maps imphoton_polarization TBB::tbb)
# The paper's method, one file per step of its phase.
imphoton_layer(imphoton_cpim FOLDERS integrators/cpim
  SOURCES imphoton/integrators/cpim/cpim.cpp imphoton/integrators/cpim/cpim_camera.cpp
    imphoton/integrators/cpim/forward_pass.cpp imphoton/integrators/cpim/imphoton_pass.cpp
    imphoton/integrators/cpim/continuation.cpp imphoton/integrators/cpim/light_guide.cpp
    imphoton/integrators/cpim/first_vertex_filter.cpp
  PUBLIC imphoton_integrators)
# The phase loop, the film and the method registry (which lists every method: above them all).
imphoton_layer(imphoton_render FOLDERS render
  SOURCES imphoton/render/film.cpp imphoton/render/light_path_balance.cpp
    imphoton/render/method_registry.cpp imphoton/render/phase_wire.cpp
    imphoton/render/renderer.cpp
  PUBLIC imphoton_cpim imphoton_integrators)
# Everything up to the renderer, for those who use it whole.
add_library(imphoton_core INTERFACE)
target_link_libraries(imphoton_core INTERFACE imphoton_render)
add_library(imphoton::core ALIAS imphoton_core)

# Sun, sky and site: on core/ only (GeographicLib only here).
imphoton_layer(imphoton_sky FOLDERS sky
  SOURCES imphoton/sky/civil_time.cpp imphoton/sky/solar_position.cpp imphoton/sky/daylight.cpp
    imphoton/sky/cie_sky.cpp imphoton/sky/site_frame.cpp imphoton/sky/environment.cpp
  PUBLIC imphoton_base PRIVATE GeographicLib::GeographicLib)
add_library(imphoton::sky ALIAS imphoton_sky)

# Glare, contrast and visibility on luminance images: on core/ only; OpenCV here.
imphoton_layer(imphoton_analysis FOLDERS analysis
  SOURCES imphoton/analysis/fisheye.cpp imphoton/analysis/glare.cpp
    imphoton/analysis/visibility.cpp imphoton/analysis/contrast.cpp
    imphoton/analysis/false_color.cpp imphoton/analysis/segmentation.cpp
  PUBLIC imphoton_base PRIVATE ${OpenCV_LIBS})
target_include_directories(imphoton_analysis PRIVATE ${OpenCV_INCLUDE_DIRS})
add_library(imphoton::analysis ALIAS imphoton_analysis)

# The parametric head-up display: optics design, geometry, LCD picture, regions (OpenCV).
imphoton_layer(imphoton_hud FOLDERS hud
  SOURCES imphoton/hud/hud_optics.cpp imphoton/hud/hud_polarization.cpp
    imphoton/hud/chain_aim.cpp imphoton/hud/eyebox_optics.cpp imphoton/hud/hud_build.cpp
    imphoton/hud/symbols.cpp imphoton/hud/hud_regions.cpp imphoton/hud/hud_metrics.cpp
    imphoton/hud/hud_findings.cpp
  PUBLIC imphoton_scene imphoton_polarization imphoton_analysis PRIVATE ${OpenCV_LIBS})
target_include_directories(imphoton_hud PRIVATE ${OpenCV_INCLUDE_DIRS})
add_library(imphoton::hud ALIAS imphoton_hud)

# Sun studies: the sun seen from the eye, sun-load on the HUD's LCD over sun directions, days
# and routes.
imphoton_layer(imphoton_sun FOLDERS sun
  SOURCES imphoton/sun/sun_view.cpp imphoton/sun/sunload.cpp imphoton/sun/sunload_map.cpp
    imphoton/sun/sunload_estimators.cpp imphoton/sun/sunload_series.cpp
  PUBLIC imphoton_integrators imphoton_hud imphoton_sky)
add_library(imphoton::sun ALIAS imphoton_sun)

# File formats: EXR (OpenEXR only here), PNG (OpenCV's codecs), text files, the convergence
# log, the run's state, SVG plots and markup text. Above render: the film is render's, its
# files are io's.
imphoton_layer(imphoton_io FOLDERS io
  SOURCES imphoton/io/text_file.cpp imphoton/io/exr.cpp imphoton/io/ies_file.cpp
    imphoton/io/eulumdat_file.cpp imphoton/io/photometric_file.cpp
    imphoton/io/photometric_tokens.cpp imphoton/io/radiance_hdr.cpp imphoton/io/png.cpp
    imphoton/io/convergence_log.cpp imphoton/io/render_state.cpp imphoton/io/svg_plot.cpp
    imphoton/io/figure.cpp imphoton/io/markup.cpp imphoton/io/analysis_input.cpp
  PUBLIC imphoton_core imphoton_analysis
  PRIVATE nlohmann_json::nlohmann_json OpenEXR::OpenEXR ${OpenCV_LIBS})
add_library(imphoton::io ALIAS imphoton_io)

# The scene file: strict JSON, one file per block, into scene descriptions (nlohmann-json here).
imphoton_layer(imphoton_scenefile FOLDERS scenefile
  SOURCES imphoton/scenefile/scene_builder.cpp imphoton/scenefile/scene_file.cpp
    imphoton/scenefile/camera_block.cpp imphoton/scenefile/material_block.cpp
    imphoton/scenefile/object_block.cpp imphoton/scenefile/light_block.cpp
    imphoton/scenefile/environment_block.cpp imphoton/scenefile/hud_block.cpp
    imphoton/scenefile/render_block.cpp
  PUBLIC imphoton_io imphoton_core imphoton_sky imphoton_hud
  PRIVATE nlohmann_json::nlohmann_json)
add_library(imphoton::scenefile ALIAS imphoton_scenefile)

# Studies, validation runs and HTML reports: the application layer under apps/ and the VTK
# module.
imphoton_layer(imphoton_study FOLDERS study
  SOURCES imphoton/study/study.cpp imphoton/study/study_report.cpp imphoton/study/run_study.cpp
    imphoton/study/condition_result.cpp imphoton/study/report.cpp imphoton/study/validation.cpp
  PUBLIC imphoton_scenefile imphoton_io imphoton_hud imphoton_sun imphoton_analysis
  PRIVATE nlohmann_json::nlohmann_json)
add_library(imphoton::study ALIAS imphoton_study)

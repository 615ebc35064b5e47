# libimphoton: the renderer (no file formats, no VTK) ...
set(CMAKE_UNITY_BUILD ${IMPHOTON_UNITY})  # the top-level CMakeLists.txt says why
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
add_library(imphoton_core STATIC
  imphoton/core/distribution.cpp
  imphoton/core/student_t.cpp
  imphoton/core/process_team.cpp
  imphoton/geometry/shapes.cpp
  imphoton/geometry/embree_scene.cpp
  imphoton/materials/material.cpp
  imphoton/polarization/mueller.cpp
  imphoton/lights/area.cpp
  imphoton/lights/envmap.cpp
  imphoton/lights/intensity_distribution.cpp
  imphoton/lights/luminaire.cpp
  imphoton/lights/emission.cpp
  imphoton/lights/light_selector.cpp
  imphoton/scene/camera.cpp
  imphoton/scene/description.cpp
  imphoton/scene/scene.cpp
  imphoton/integrators/direct_lighting.cpp
  imphoton/integrators/integrator.cpp
  imphoton/integrators/method_registry.cpp
  imphoton/integrators/path_tracer.cpp
  imphoton/integrators/polarized_chain.cpp
  imphoton/integrators/photon_common.cpp
  imphoton/integrators/photon_mapper.cpp
  imphoton/integrators/cpim/cpim.cpp
  imphoton/integrators/cpim/cpim_camera.cpp
  imphoton/integrators/cpim/forward_pass.cpp
  imphoton/integrators/cpim/imphoton_pass.cpp
  imphoton/integrators/cpim/continuation.cpp
  imphoton/integrators/cpim/light_guide.cpp
  imphoton/integrators/cpim/first_vertex_filter.cpp
  imphoton/integrators/quarter_split.cpp
  imphoton/integrators/window_chain.cpp
  imphoton/maps/hash_grid.cpp
  imphoton/maps/imphoton_map.cpp
  imphoton/render/film.cpp
  imphoton/render/light_path_balance.cpp
  imphoton/render/phase_wire.cpp
  imphoton/render/renderer.cpp)
add_library(imphoton::core ALIAS imphoton_core)
target_include_directories(imphoton_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_core PUBLIC TBB::tbb PRIVATE embree imphoton_warnings)
set_target_properties(imphoton_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Sun, sky and site: depends on core only.
add_library(imphoton_sky STATIC
  imphoton/sky/civil_time.cpp
  imphoton/sky/solar_position.cpp
  imphoton/sky/daylight.cpp
  imphoton/sky/cie_sky.cpp
  imphoton/sky/site_frame.cpp
  imphoton/sky/environment.cpp)
add_library(imphoton::sky ALIAS imphoton_sky)
target_include_directories(imphoton_sky PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_sky PRIVATE GeographicLib::GeographicLib imphoton_warnings)
set_target_properties(imphoton_sky PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Glare, contrast and visibility on luminance images: depends on core only; OpenCV here.
add_library(imphoton_analysis STATIC
  imphoton/analysis/fisheye.cpp
  imphoton/analysis/glare.cpp
  imphoton/analysis/visibility.cpp
  imphoton/analysis/contrast.cpp
  imphoton/analysis/false_color.cpp
  imphoton/analysis/segmentation.cpp)
add_library(imphoton::analysis ALIAS imphoton_analysis)
target_include_directories(imphoton_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_analysis PRIVATE ${OpenCV_LIBS} imphoton_warnings)
target_include_directories(imphoton_analysis PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(imphoton_analysis PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The parametric head-up display: optics design, geometry, LCD picture, regions (OpenCV).
add_library(imphoton_hud STATIC
  imphoton/hud/hud_optics.cpp
  imphoton/hud/hud_polarization.cpp
  imphoton/hud/chain_aim.cpp
  imphoton/hud/eyebox_optics.cpp
  imphoton/hud/hud_build.cpp
  imphoton/hud/symbols.cpp
  imphoton/hud/hud_regions.cpp
  imphoton/hud/hud_metrics.cpp
  imphoton/hud/hud_findings.cpp)
add_library(imphoton::hud ALIAS imphoton_hud)
target_include_directories(imphoton_hud PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_hud PUBLIC imphoton_core imphoton_analysis PRIVATE ${OpenCV_LIBS} imphoton_warnings)
target_include_directories(imphoton_hud PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(imphoton_hud PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Sun studies: the sun seen from the eye, sun-load on the HUD's LCD over sun directions, days
# and routes.
add_library(imphoton_sun STATIC
  imphoton/sun/sun_view.cpp
  imphoton/sun/sunload.cpp
  imphoton/sun/sunload_map.cpp
  imphoton/sun/sunload_series.cpp)
add_library(imphoton::sun ALIAS imphoton_sun)
target_include_directories(imphoton_sun PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_sun PUBLIC imphoton_core imphoton_hud imphoton_sky PRIVATE TBB::tbb imphoton_warnings)
set_target_properties(imphoton_sun PROPERTIES POSITION_INDEPENDENT_CODE ON)

# File formats: EXR (OpenEXR only here), PNG (OpenCV's codecs), text files, the convergence
# log, SVG plots and markup text. Nothing below render depends on them.
add_library(imphoton_io STATIC
  imphoton/io/text_file.cpp
  imphoton/io/exr.cpp
  imphoton/io/ies_file.cpp
  imphoton/io/eulumdat_file.cpp
  imphoton/io/photometric_file.cpp
  imphoton/io/photometric_tokens.cpp
  imphoton/io/radiance_hdr.cpp
  imphoton/io/png.cpp
  imphoton/io/convergence_log.cpp
  imphoton/io/render_state.cpp
  imphoton/io/svg_plot.cpp
  imphoton/io/figure.cpp
  imphoton/io/markup.cpp
  imphoton/io/analysis_input.cpp)
add_library(imphoton::io ALIAS imphoton_io)
target_include_directories(imphoton_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_io PUBLIC imphoton_core imphoton_analysis
  PRIVATE nlohmann_json::nlohmann_json OpenEXR::OpenEXR ${OpenCV_LIBS} imphoton_warnings)
set_target_properties(imphoton_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The scene file: strict JSON, one file per block, into scene descriptions (nlohmann-json here).
add_library(imphoton_scenefile STATIC
  imphoton/scenefile/scene_builder.cpp
  imphoton/scenefile/scene_file.cpp
  imphoton/scenefile/camera_block.cpp
  imphoton/scenefile/material_block.cpp
  imphoton/scenefile/object_block.cpp
  imphoton/scenefile/light_block.cpp
  imphoton/scenefile/environment_block.cpp
  imphoton/scenefile/hud_block.cpp
  imphoton/scenefile/render_block.cpp)
add_library(imphoton::scenefile ALIAS imphoton_scenefile)
target_include_directories(imphoton_scenefile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_scenefile PUBLIC imphoton_io imphoton_core imphoton_sky imphoton_hud
  PRIVATE nlohmann_json::nlohmann_json imphoton_warnings)
set_target_properties(imphoton_scenefile PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Studies, validation runs and HTML reports: the application layer under apps/ and the VTK
# module.
add_library(imphoton_study STATIC
  imphoton/study/study.cpp
  imphoton/study/study_report.cpp
  imphoton/study/run_study.cpp
  imphoton/study/condition_result.cpp
  imphoton/study/report.cpp
  imphoton/study/validation.cpp)
add_library(imphoton::study ALIAS imphoton_study)
target_include_directories(imphoton_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(imphoton_study PUBLIC imphoton_scenefile imphoton_io imphoton_hud
  imphoton_sun imphoton_analysis imphoton_core PRIVATE nlohmann_json::nlohmann_json imphoton_warnings)
set_target_properties(imphoton_study PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(GTest REQUIRED)
include(GoogleTest)

# Tests mix float and double freely in their reference arithmetic: no -Wdouble-promotion.
add_library(imphoton_test_warnings INTERFACE)
target_compile_options(imphoton_test_warnings INTERFACE -Wall -Wextra)
# The tests' own code is glue around the libraries, which keep their -O3: -O1 compiles it a
# third faster, and the renders a test runs cost the same.
target_compile_options(imphoton_test_warnings INTERFACE $<$<NOT:$<CONFIG:Debug>>:-O1>)

# Unit tests of the library: sampling, BSDFs, lights, film.
add_executable(imphoton_unit_tests
  unit/sampling_test.cpp
  unit/student_t_test.cpp
  unit/phase_wire_test.cpp
  unit/bsdf_test.cpp
  unit/polarization_test.cpp
  unit/light_test.cpp
  unit/film_test.cpp
  unit/camera_material_test.cpp
  unit/maps_test.cpp
  unit/light_path_balance_test.cpp
  unit/first_vertex_filter_test.cpp
  unit/imphoton_depth_test.cpp
  unit/method_registry_test.cpp
  unit/sample_tag_test.cpp)
target_link_libraries(imphoton_unit_tests PRIVATE imphoton_core GTest::gtest_main imphoton_test_warnings)
target_include_directories(imphoton_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(imphoton_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Sun position and civil time.
add_executable(imphoton_sky_tests unit/solar_position_test.cpp)
target_link_libraries(imphoton_sky_tests PRIVATE imphoton_sky imphoton_core GTest::gtest_main imphoton_test_warnings)
gtest_discover_tests(imphoton_sky_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;sky")

# The validation suite's statistics (imphoton validate, --coverage).
add_executable(imphoton_validation_tests unit/validation_test.cpp)
target_link_libraries(imphoton_validation_tests PRIVATE imphoton_study GTest::gtest_main imphoton_test_warnings)
gtest_discover_tests(imphoton_validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Glare and visibility analysis.
add_executable(imphoton_analysis_tests unit/glare_test.cpp unit/visibility_test.cpp)
target_link_libraries(imphoton_analysis_tests PRIVATE imphoton_analysis imphoton_core GTest::gtest_main imphoton_test_warnings)
gtest_discover_tests(imphoton_analysis_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;analysis")

# Whole-scene renders against closed-form answers, with tolerances from the error estimate.
add_executable(imphoton_scene_tests
  scenes/analytic_test.cpp
  scenes/determinism_test.cpp
  scenes/packet_test.cpp
  scenes/reference_error_test.cpp
  scenes/resume_test.cpp
  scenes/stiff_test.cpp
  scenes/guided_light_paths_test.cpp
  scenes/bias_test.cpp
  scenes/luminaire_test.cpp
  scenes/window_test.cpp
  scenes/roulette_test.cpp)
target_link_libraries(imphoton_scene_tests PRIVATE imphoton_core imphoton_io GTest::gtest_main imphoton_test_warnings)
target_include_directories(imphoton_scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(imphoton_scene_tests PRIVATE IMPHOTON_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(imphoton_scene_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS scene)

# Sun studies: the sun seen from the eye, the sun-load on a receiver.
add_executable(imphoton_sun_tests sun/sun_view_test.cpp sun/sunload_test.cpp)
target_link_libraries(imphoton_sun_tests PRIVATE imphoton_sun imphoton_analysis imphoton_core GTest::gtest_main imphoton_test_warnings)
target_include_directories(imphoton_sun_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(imphoton_sun_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "scene;sun")

# Scene files and bad input: exact messages.
add_executable(imphoton_io_tests cli/scene_file_test.cpp cli/exr_test.cpp cli/photometric_file_test.cpp
  cli/radiance_hdr_test.cpp)
target_link_libraries(imphoton_io_tests PRIVATE imphoton_scenefile imphoton_io OpenEXR::OpenEXR
  ${OpenCV_LIBS} GTest::gtest_main imphoton_test_warnings)
target_include_directories(imphoton_io_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
if (IMPHOTON_VTK)
  target_sources(imphoton_io_tests PRIVATE cli/mesh_file_test.cpp)
  target_link_libraries(imphoton_io_tests PRIVATE imphoton_vtk_meshio)
endif ()
target_compile_definitions(imphoton_io_tests PRIVATE IMPHOTON_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  IMPHOTON_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(imphoton_io_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;io")

# The command line itself.
add_test(NAME cli.help COMMAND imphoton render --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "--target-error" LABELS cli)
add_test(NAME cli.missing_scene COMMAND imphoton render ${CMAKE_CURRENT_BINARY_DIR}/no-such-scene.json)
set_tests_properties(cli.missing_scene PROPERTIES WILL_FAIL TRUE LABELS cli)
add_test(NAME cli.render_cornell
  COMMAND imphoton render ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json -o ${CMAKE_CURRENT_BINARY_DIR}/cli/cornell.exr
          --width 32 --height 32 --phases 3 --quiet)
set_tests_properties(cli.render_cornell PROPERTIES
  PASS_REGULAR_EXPRESSION "luminance image: .*cornell.exr.*preview: .*cornell.png.*convergence log: .*cornell.log.json"
  LABELS cli)
add_test(NAME cli.bad_scene_message
  COMMAND imphoton render ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/unknown_material.json)
set_tests_properties(cli.bad_scene_message PROPERTIES
  PASS_REGULAR_EXPRESSION "unknown_material.json: objects\\[0\\].material: unknown material 'steel'"
  LABELS cli)

# docs/cli.md in step with every subcommand's --help; the README's first scene as it is written.
add_test(NAME cli.docs_match_help
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/docs_cli_test.sh $<TARGET_FILE:imphoton> ${PROJECT_SOURCE_DIR}/docs/cli.md)
set_tests_properties(cli.docs_match_help PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "docs/cli.md matches --help of: render .* sunload")
add_test(NAME cli.readme_first_scene
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_first_scene_test.sh $<TARGET_FILE:imphoton>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli/readme_first_scene)
set_tests_properties(cli.readme_first_scene PROPERTIES LABELS cli PASS_REGULAR_EXPRESSION "README first scene renders")

# docs/architecture.md's library table and digest count against the tree.
add_test(NAME docs.architecture_claims
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/architecture_claims_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.architecture_claims PROPERTIES LABELS "unit;docs"
  PASS_REGULAR_EXPRESSION "architecture claims hold")

# The analytic scenes through the command line: the EXR against the closed forms.
add_executable(imphoton_cli_tests cli/analytic_cli_test.cpp cli/resume_cli_test.cpp)
target_link_libraries(imphoton_cli_tests PRIVATE imphoton_io GTest::gtest_main imphoton_test_warnings)
target_include_directories(imphoton_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(imphoton_cli_tests PRIVATE IMPHOTON_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  IMPHOTON_CLI="$<TARGET_FILE:imphoton>")
add_dependencies(imphoton_cli_tests imphoton)
gtest_discover_tests(imphoton_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# pt, pm and cpim against the committed path-traced references.
add_executable(imphoton_method_tests scenes/method_agreement_test.cpp scenes/environment_test.cpp
  scenes/light_balance_test.cpp scenes/polarization_test.cpp)
target_link_libraries(imphoton_method_tests PRIVATE imphoton_scenefile imphoton_io GTest::gtest_main imphoton_test_warnings)
target_include_directories(imphoton_method_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(imphoton_method_tests PRIVATE IMPHOTON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(imphoton_method_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS method)

# The parametric HUD: optics, bad parameters, rendered symbol and spot.
add_executable(imphoton_hud_tests hud/hud_test.cpp hud/eyebox_optics_test.cpp)
target_link_libraries(imphoton_hud_tests PRIVATE imphoton_study imphoton_scenefile imphoton_io GTest::gtest_main imphoton_test_warnings)
target_include_directories(imphoton_hud_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(imphoton_hud_tests PRIVATE IMPHOTON_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(imphoton_hud_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "scene;hud")

add_test(NAME cli.interrupt_writes_outputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/interrupt_test.sh $<TARGET_FILE:imphoton>
          ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json ${CMAKE_CURRENT_BINARY_DIR}/cli/interrupted)
set_tests_properties(cli.interrupt_writes_outputs PROPERTIES PASS_REGULAR_EXPRESSION "interrupt test passed" LABELS cli)

# imphoton sun: the published SPA example through the command line, and a bad latitude.
add_test(NAME cli.sun_published_example
  COMMAND imphoton sun --lat 39.742476 --lon -105.1786 --time 2003-10-17T12:30:30-07:00
          --elevation 1830.14 --pressure 820 --temperature 11 --delta-t 67)
set_tests_properties(cli.sun_published_example PROPERTIES
  PASS_REGULAR_EXPRESSION "\"zenith_deg\": 50.1116[12].*\"azimuth_deg\": 194.3402[34].*\"sunrise\": \"2003-10-17T06:12:4"
  LABELS cli)
add_test(NAME cli.sun_bad_latitude COMMAND imphoton sun --lat 91 --lon 0 --time 2026-06-21T12:00:00Z)
set_tests_properties(cli.sun_bad_latitude PROPERTIES WILL_FAIL TRUE LABELS cli)
add_test(NAME cli.sun_bad_latitude_message COMMAND imphoton sun --lat 91 --lon 0 --time 2026-06-21T12:00:00Z)
set_tests_properties(cli.sun_bad_latitude_message PROPERTIES
  PASS_REGULAR_EXPRESSION "imphoton: error: latitude: 91.000000 is outside \\[-90, 90\\] degrees" LABELS cli)
add_test(NAME cli.sun_bad_time_message COMMAND imphoton sun --lat 48 --lon 11 --time "21.6.2026 08:30")
set_tests_properties(cli.sun_bad_time_message PROPERTIES
  PASS_REGULAR_EXPRESSION "is not an ISO 8601 time" LABELS cli)
add_test(NAME cli.sun_route
  COMMAND imphoton sun --route ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/route.csv --time 2026-06-21T18:00:00+02:00)
set_tests_properties(cli.sun_route PROPERTIES
  PASS_REGULAR_EXPRESSION "\"heading_deg\": 0.000000.*\"sun_relative_azimuth_deg\": -87.0.*\"heading_deg\": 89.99"
  LABELS cli)

# imphoton glare on a fisheye render of a site with the sun in view.
add_test(NAME cli.render_fisheye
  COMMAND imphoton render ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/fisheye_sun.json -o ${CMAKE_CURRENT_BINARY_DIR}/cli/fisheye.exr --quiet)
set_tests_properties(cli.render_fisheye PROPERTIES FIXTURES_SETUP fisheye LABELS cli)
add_test(NAME cli.glare_fisheye COMMAND imphoton glare ${CMAKE_CURRENT_BINARY_DIR}/cli/fisheye.exr)
set_tests_properties(cli.glare_fisheye PROPERTIES FIXTURES_REQUIRED fisheye
  PASS_REGULAR_EXPRESSION "\"projection\": \"equidistant\".*\"ev_lx\": [0-9].*\"dgp\": .*\"ugr\": .*\"dgi\": .*\"veiling_luminance_cd_m2\": .*\"sources\": \\[.*\"position_index\""
  LABELS cli)
# -o OUT.hdr: a Radiance picture with its VIEW line; glare the same from it as from the EXR.
add_test(NAME cli.render_hdr
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/hdr_cli_test.sh $<TARGET_FILE:imphoton>
          ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/fisheye_sun.json ${CMAKE_CURRENT_BINARY_DIR}/cli/hdr)
set_tests_properties(cli.render_hdr PROPERTIES PASS_REGULAR_EXPRESSION "hdr cli test passed" LABELS cli)
add_test(NAME cli.glare_rejects_perspective COMMAND imphoton glare ${PROJECT_SOURCE_DIR}/data/references/cornell_pt.exr)
set_tests_properties(cli.glare_rejects_perspective PROPERTIES
  PASS_REGULAR_EXPRESSION "glare analysis needs a fisheye image, the header says perspective" LABELS cli)
add_test(NAME cli.glare_not_an_exr COMMAND imphoton glare ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/route.csv --projection equidistant)
set_tests_properties(cli.glare_not_an_exr PROPERTIES
  PASS_REGULAR_EXPRESSION "route.csv: not a readable OpenEXR file" LABELS cli)

# imphoton contrast on the Cornell reference: the lamp against the ceiling, and a mask of the wrong size.
add_test(NAME cli.contrast_lamp
  COMMAND imphoton contrast ${PROJECT_SOURCE_DIR}/data/references/cornell_pt.exr
          --target ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/cornell_target.png
          --background ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/cornell_background.png)
set_tests_properties(cli.contrast_lamp PROPERTIES
  PASS_REGULAR_EXPRESSION "\"target_luminance_cd_m2\": .*\"weber_contrast\": .*\"michelson_contrast\": .*\"contrast_ratio\": .*\"target_size_arcmin\": .*\"threshold_delta_l_cd_m2\": .*\"visibility_level\": .*\"visible\": true"
  LABELS cli)
add_test(NAME cli.contrast_mask_size
  COMMAND imphoton contrast ${PROJECT_SOURCE_DIR}/data/references/cornell_pt.exr
          --target ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/small.png
          --background ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/cornell_background.png)
set_tests_properties(cli.contrast_mask_size PROPERTIES
  PASS_REGULAR_EXPRESSION "small.png: mask is 16 x 16 pixels, the image 128 x 128" LABELS cli)
add_test(NAME cli.falsecolor_fisheye
  COMMAND imphoton falsecolor ${CMAKE_CURRENT_BINARY_DIR}/cli/fisheye.exr -o ${CMAKE_CURRENT_BINARY_DIR}/cli/fisheye_fc.png)
set_tests_properties(cli.falsecolor_fisheye PROPERTIES FIXTURES_REQUIRED fisheye
  PASS_REGULAR_EXPRESSION "wrote .*fisheye_fc.png" LABELS cli)
add_test(NAME cli.falsecolor_bad_scale
  COMMAND imphoton falsecolor ${PROJECT_SOURCE_DIR}/data/references/cornell_pt.exr --min 100 --max 10 -o ${CMAKE_CURRENT_BINARY_DIR}/cli/bad.png)
set_tests_properties(cli.falsecolor_bad_scale PROPERTIES
  PASS_REGULAR_EXPRESSION "falsecolor: the maximum must exceed the minimum" LABELS cli)

# The HTML report renders in headless Chromium with no console message.
add_test(NAME cli.report_in_chromium
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_test.sh $<TARGET_FILE:imphoton>
          ${CMAKE_CURRENT_BINARY_DIR}/cli/fisheye.log.json ${CMAKE_CURRENT_BINARY_DIR}/cli/report)
set_tests_properties(cli.report_in_chromium PROPERTIES FIXTURES_REQUIRED fisheye
  PASS_REGULAR_EXPRESSION "report test passed" LABELS cli TIMEOUT 180)
# The report's contrast table agrees with imphoton contrast (same image, masks and observer).
add_test(NAME cli.report_contrast_agrees
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_contrast_test.sh $<TARGET_FILE:imphoton>
          ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json
          ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/cornell_target.png
          ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/cornell_background.png
          ${CMAKE_CURRENT_BINARY_DIR}/cli/report_contrast)
set_tests_properties(cli.report_contrast_agrees PROPERTIES
  PASS_REGULAR_EXPRESSION "report and contrast agree" LABELS cli)
# --reference-region: a HUD's regions need a HUD, and any region a reference.
add_test(NAME cli.reference_region_needs_hud
  COMMAND imphoton render ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json --width 128 --height 128
          --phases 1 --reference ${PROJECT_SOURCE_DIR}/data/references/cornell_pt.exr
          --reference-region spot -o ${CMAKE_CURRENT_BINARY_DIR}/cli/region.exr)
set_tests_properties(cli.reference_region_needs_hud PROPERTIES
  PASS_REGULAR_EXPRESSION "--reference-region spot: .*cornell.json has no 'hud' block \\(give a mask PNG instead\\)"
  LABELS cli)
add_test(NAME cli.reference_region_needs_reference
  COMMAND imphoton render ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json --phases 1
          --reference-region spot -o ${CMAKE_CURRENT_BINARY_DIR}/cli/region.exr)
set_tests_properties(cli.reference_region_needs_reference PROPERTIES
  PASS_REGULAR_EXPRESSION "--reference-region: needs --reference" LABELS cli)
add_test(NAME cli.contrast_auto
  COMMAND imphoton contrast ${PROJECT_SOURCE_DIR}/data/references/cornell_pt.exr --auto
          --region ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/cornell_lamp_region.png)
set_tests_properties(cli.contrast_auto PROPERTIES
  PASS_REGULAR_EXPRESSION "\"target_luminance_cd_m2\": [0-9][0-9][0-9][0-9].*\"visible\": true" LABELS cli)
add_test(NAME cli.contrast_needs_masks COMMAND imphoton contrast ${PROJECT_SOURCE_DIR}/data/references/cornell_pt.exr)
set_tests_properties(cli.contrast_needs_masks PROPERTIES
  PASS_REGULAR_EXPRESSION "give --target and --background masks, or --auto" LABELS cli)
add_test(NAME cli.glare_task_zone COMMAND imphoton glare ${CMAKE_CURRENT_BINARY_DIR}/cli/fisheye.exr --task-zone 48 48 5)
set_tests_properties(cli.glare_task_zone PROPERTIES FIXTURES_REQUIRED fisheye
  PASS_REGULAR_EXPRESSION "\"task_luminance_cd_m2\": [1-9]" LABELS cli)

# imphoton under mpirun: validate's case-method pairs dealt to two ranks, one table in the
# list's order from rank 0; a rank that fails ends both with its message (no hang).
if (IMPHOTON_CLI_HAS_MPI)
  find_program(IMPHOTON_CLI_MPIRUN mpirun)
endif ()
if (IMPHOTON_CLI_HAS_MPI AND IMPHOTON_CLI_MPIRUN)
  set(IMPHOTON_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_plm=isolated;OMPI_MCA_btl_vader_single_copy_mechanism=none")
  # The ranks' progress lines (stderr) reach mpirun in any order and may cut into rank 0's
  # table: the table tests read stdout alone.
  add_test(NAME cli.validate_mpi
    COMMAND bash -c "\"$0\" -np 2 --oversubscribe \"$1\" validate --time 0.3 --case 'uniform sky' --case 'point source' 2>/dev/null"
            ${IMPHOTON_CLI_MPIRUN} $<TARGET_FILE:imphoton>)
  set_tests_properties(cli.validate_mpi PROPERTIES LABELS "cli;mpi" ENVIRONMENT "${IMPHOTON_MPI_ENV}"
    PASS_REGULAR_EXPRESSION "\\| case \\|[^\n]*\n[^\n]*\n\\| point source over a diffuse plane \\(image mean\\) \\| pt \\|[^\n]*\n\\| point source over a diffuse plane \\(image mean\\) \\| pm \\|.*\\| point source over a diffuse plane, off-axis strip \\| cpim \\|[^\n]*\n9 passed, 0 failed")
  add_test(NAME cli.validate_mpi_coverage
    COMMAND bash -c "\"$0\" -np 2 --oversubscribe \"$1\" validate --coverage --seeds 2 --times 0.2,0.5 --method pt --method cpim --case 'reflectance 0.5' --case 'uniform sky' 2>/dev/null"
            ${IMPHOTON_CLI_MPIRUN} $<TARGET_FILE:imphoton>)
  set_tests_properties(cli.validate_mpi_coverage PROPERTIES LABELS "cli;mpi" ENVIRONMENT "${IMPHOTON_MPI_ENV}"
    PASS_REGULAR_EXPRESSION "\\| cpim \\| 0.2 \\| 4 \\|.*\\| cpim \\| 0.5 \\| 4 \\|.*\\| pt \\| 0.2 \\| 4 \\|.*\\| pt \\| 0.5 \\| 4 \\|.*method-time rows below 90")
  add_test(NAME cli.validate_mpi_failing_rank
    COMMAND ${IMPHOTON_CLI_MPIRUN} -np 2 --oversubscribe $<TARGET_FILE:imphoton> validate --time 0.3
            --method pt --cases ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/mpi_cases.json)
  set_tests_properties(cli.validate_mpi_failing_rank PROPERTIES LABELS "cli;mpi" TIMEOUT 60
    ENVIRONMENT "${IMPHOTON_MPI_ENV}"
    PASS_REGULAR_EXPRESSION "imphoton: error \\(rank 1 of 2\\): .*sky_plane.json: the case's region lies outside the image")
  # A study's conditions shared by two ranks: one process's summary; a resumed shared study; a
  # rank whose condition fails ends both with its message.
  add_test(NAME cli.study_mpi
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_mpi_test.sh ${IMPHOTON_CLI_MPIRUN}
            $<TARGET_FILE:imphoton> ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_mpi_study.json
            ${CMAKE_CURRENT_BINARY_DIR}/cli/study_mpi)
  set_tests_properties(cli.study_mpi PROPERTIES LABELS "cli;mpi" TIMEOUT 300
    ENVIRONMENT "${IMPHOTON_MPI_ENV}" PASS_REGULAR_EXPRESSION "study mpi test passed")
  add_test(NAME cli.study_mpi_failing_rank
    COMMAND ${IMPHOTON_CLI_MPIRUN} -np 2 --oversubscribe $<TARGET_FILE:imphoton> study --quiet
            --phases 2 ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_mpi_bad_study.json
            -o ${CMAKE_CURRENT_BINARY_DIR}/cli/study_mpi_bad)
  set_tests_properties(cli.study_mpi_failing_rank PROPERTIES LABELS "cli;mpi" TIMEOUT 120
    ENVIRONMENT "${IMPHOTON_MPI_ENV}"
    PASS_REGULAR_EXPRESSION "imphoton: error \\(rank 1 of 2\\): [^\n]*hud_mpi_bad_study.json: conditions\\[1\\] \\(night, sun in view\\?\\)[^\n]*: the condition expects the sun in view")
  # Sun-load's map and series shared by two ranks: the numbers of one process.
  add_test(NAME cli.sunload_mpi
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sunload_mpi_test.sh ${IMPHOTON_CLI_MPIRUN}
            $<TARGET_FILE:imphoton> ${PROJECT_SOURCE_DIR}/data/hud/hud.json
            ${CMAKE_CURRENT_BINARY_DIR}/cli/sunload_mpi)
  set_tests_properties(cli.sunload_mpi PROPERTIES LABELS "cli;mpi" TIMEOUT 300
    ENVIRONMENT "${IMPHOTON_MPI_ENV}" PASS_REGULAR_EXPRESSION "sunload mpi test passed")
  # A render's phases shared by 2 and 3 ranks: the image of one process, bit for bit.
  add_executable(imphoton_mpi_tests cli/mpi_render_test.cpp)
  target_link_libraries(imphoton_mpi_tests PRIVATE imphoton_io GTest::gtest_main imphoton_test_warnings)
  target_compile_definitions(imphoton_mpi_tests PRIVATE IMPHOTON_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    IMPHOTON_CLI="$<TARGET_FILE:imphoton>" IMPHOTON_MPIRUN="${IMPHOTON_CLI_MPIRUN}")
  add_dependencies(imphoton_mpi_tests imphoton)
  gtest_discover_tests(imphoton_mpi_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS mpi)
endif ()

# A short run of the validation suite (the full one: imphoton validate, docs/validation.md).
add_test(NAME cli.validate_times_need_coverage COMMAND imphoton validate --times 1,2)
set_tests_properties(cli.validate_times_need_coverage PROPERTIES PASS_REGULAR_EXPRESSION "--times requires --coverage" LABELS cli)
# A short coverage measurement: two cases, two seeds, read off at 0.2 and 0.5 s.
add_test(NAME cli.validate_coverage_short
  COMMAND imphoton validate --coverage --seeds 2 --times 0.2,0.5 --method pt --method cpim --case "reflectance 0.5" --case "uniform sky")
set_tests_properties(cli.validate_coverage_short PROPERTIES PASS_REGULAR_EXPRESSION "\\| pt \\| 0.5 \\| 4 \\|.*method-time rows below 90" LABELS "cli;validate")
add_test(NAME cli.validate_short
  COMMAND imphoton validate --time 1 --method pt --method cpim --case "point source" --case "uniform sky"
          --case "plate" --case "reflectance 0.5" --json ${CMAKE_CURRENT_BINARY_DIR}/cli/validation.json)
set_tests_properties(cli.validate_short PROPERTIES PASS_REGULAR_EXPRESSION "^.*10 passed, 0 failed" LABELS "cli;validate")

# imphoton study: two night conditions end to end, and a bad override.
add_test(NAME cli.study_night
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_test.sh $<TARGET_FILE:imphoton>
          ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_night_study.json ${CMAKE_CURRENT_BINARY_DIR}/cli/study)
set_tests_properties(cli.study_night PROPERTIES PASS_REGULAR_EXPRESSION "study test passed" LABELS cli TIMEOUT 120)
add_test(NAME cli.study_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_resume_test.sh $<TARGET_FILE:imphoton>
          ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_night_study.json ${CMAKE_CURRENT_BINARY_DIR}/cli/study_resume)
set_tests_properties(cli.study_resume PROPERTIES PASS_REGULAR_EXPRESSION "study resume test passed" LABELS cli TIMEOUT 120)
# imphoton sunload: the HUD's map end to end, and its bad input (exact messages).
add_test(NAME cli.sunload_hud
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sunload_test.sh $<TARGET_FILE:imphoton>
          ${PROJECT_SOURCE_DIR}/data/hud/hud.json ${CMAKE_CURRENT_BINARY_DIR}/cli/sunload)
set_tests_properties(cli.sunload_hud PROPERTIES PASS_REGULAR_EXPRESSION "sunload test passed" LABELS cli TIMEOUT 120)
# Numeric flags out of range say the range in words; an image too large for imphoton is refused
# with its numbers; --spp that is not a multiple of the samples per phase says what it rendered.
add_test(NAME cli.negative_time COMMAND imphoton render ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json --time -1)
set_tests_properties(cli.negative_time PROPERTIES PASS_REGULAR_EXPRESSION "--time: must be >= 0, got -1" LABELS cli)
add_test(NAME cli.zero_width COMMAND imphoton render ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json --width 0)
set_tests_properties(cli.zero_width PROPERTIES PASS_REGULAR_EXPRESSION "--width: must be > 0, got 0" LABELS cli)
add_test(NAME cli.huge_image COMMAND imphoton render ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json --width 100000 --height 100000)
set_tests_properties(cli.huge_image PROPERTIES PASS_REGULAR_EXPRESSION
  "camera: an image of 100000 x 100000 pixels \\(10000000000\\) would need at least 890 GB" LABELS cli)
add_test(NAME cli.light_paths_beyond_memory COMMAND imphoton render ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json --method pm --light-paths 10000000000000 --width 16 --height 16 --phases 1
  -o ${CMAKE_CURRENT_BINARY_DIR}/cli/lp_memory.exr --quiet)
set_tests_properties(cli.light_paths_beyond_memory PROPERTIES PASS_REGULAR_EXPRESSION "render.light_paths_per_phase: 10000000000000 light paths would need about 320000 GB for a phase's photon maps [(]32 bytes per light path, about one photon record each[)], more than the .* GB they may use" LABELS cli)
add_test(NAME cli.spp_one COMMAND imphoton render ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json --spp 1 --width 16 --height 16
  -o ${CMAKE_CURRENT_BINARY_DIR}/cli/spp_one.exr)
set_tests_properties(cli.spp_one PROPERTIES PASS_REGULAR_EXPRESSION
  "render.spp 1 is not a multiple of render.samples_per_phase \\(4\\): whole phases were rendered, 4 samples per pixel" LABELS cli)
add_test(NAME cli.sunload_no_hud COMMAND imphoton sunload ${PROJECT_SOURCE_DIR}/data/scenes/cornell.json --quiet)
set_tests_properties(cli.sunload_no_hud PROPERTIES
  PASS_REGULAR_EXPRESSION "cornell.json: hud: the scene has no 'hud' block \\(sunload maps a HUD's LCD\\)" LABELS cli)
add_test(NAME cli.sunload_zero_step COMMAND imphoton sunload ${PROJECT_SOURCE_DIR}/data/hud/hud.json --azimuth-step 0 --quiet)
set_tests_properties(cli.sunload_zero_step PROPERTIES
  PASS_REGULAR_EXPRESSION "--azimuth-step: must be in \\(0, 360\\] degrees" LABELS cli)
add_test(NAME cli.sunload_zero_elevation_step COMMAND imphoton sunload ${PROJECT_SOURCE_DIR}/data/hud/hud.json --elevation-step 0 --quiet)
set_tests_properties(cli.sunload_zero_elevation_step PROPERTIES
  PASS_REGULAR_EXPRESSION "--elevation-step: must be in \\(0, 90\\] degrees" LABELS cli)

# imphoton study with the sun in view: the sun's fields, its eye illuminance and veil.
add_test(NAME cli.study_sun_in_view
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_sun_test.sh $<TARGET_FILE:imphoton>
          ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_sun_view_study.json ${CMAKE_CURRENT_BINARY_DIR}/cli/sun_view_study)
set_tests_properties(cli.study_sun_in_view PROPERTIES PASS_REGULAR_EXPRESSION "study sun test passed" LABELS cli TIMEOUT 120)
add_test(NAME cli.sunload_series
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sunload_series_test.sh $<TARGET_FILE:imphoton>
          ${PROJECT_SOURCE_DIR}/data/hud/hud.json ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/route_north_east.txt
          ${CMAKE_CURRENT_BINARY_DIR}/cli/sunload_series)
set_tests_properties(cli.sunload_series PROPERTIES PASS_REGULAR_EXPRESSION "sunload series test passed" LABELS cli TIMEOUT 120)
add_test(NAME cli.sunload_bad_date COMMAND imphoton sunload ${PROJECT_SOURCE_DIR}/data/hud/hud.json --date 2026-02-30)
set_tests_properties(cli.sunload_bad_date PROPERTIES
  PASS_REGULAR_EXPRESSION "--date: '2026-02-30' is not a date \\(YYYY-MM-DD\\)" LABELS cli)
add_test(NAME cli.sunload_short_route COMMAND imphoton sunload ${PROJECT_SOURCE_DIR}/data/hud/hud.json
  --route ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/route_one_point.txt --start 2026-06-21T11:00:00+02:00)
set_tests_properties(cli.sunload_short_route PROPERTIES
  PASS_REGULAR_EXPRESSION "--route: needs at least two waypoints, got 1" LABELS cli)
add_test(NAME cli.sunload_zero_minute_step COMMAND imphoton sunload ${PROJECT_SOURCE_DIR}/data/hud/hud.json --date 2026-06-21 --step-min 0)
set_tests_properties(cli.sunload_zero_minute_step PROPERTIES
  PASS_REGULAR_EXPRESSION "--step-min: must be in \\(0, 1440\\] minutes" LABELS cli)

# A condition that expects the sun in view while the disc is hidden is refused before it
# renders, by its expect block or by its name, naming the condition and what hides the sun.
add_test(NAME cli.study_sun_hidden
  COMMAND imphoton study ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_sun_hidden_study.json -o ${CMAKE_CURRENT_BINARY_DIR}/cli/sun_hidden_study)
set_tests_properties(cli.study_sun_hidden PROPERTIES
  PASS_REGULAR_EXPRESSION "hud_sun_hidden_study.json: conditions\\[0\\] \\(low sun behind building 1\\) on .*hud.json: the condition expects the sun in view, but the solar disc is hidden from the eye behind objects\\[7\\] \\(building 1\\) \\(visible fraction 0.000"
  LABELS cli TIMEOUT 60)
add_test(NAME cli.study_sun_named
  COMMAND imphoton study ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_sun_named_study.json -o ${CMAKE_CURRENT_BINARY_DIR}/cli/sun_named_study)
set_tests_properties(cli.study_sun_named PROPERTIES
  PASS_REGULAR_EXPRESSION "conditions\\[0\\] \\(noon, Sun in view\\) on .*hud.json: the condition expects the sun in view, but the solar disc is outside the fisheye, more than 90 deg from the line of sight"
  LABELS cli TIMEOUT 60)
add_test(NAME cli.study_sun_unexpected
  COMMAND imphoton study ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_sun_unexpected_study.json -o ${CMAKE_CURRENT_BINARY_DIR}/cli/sun_unexpected_study)
set_tests_properties(cli.study_sun_unexpected PROPERTIES
  PASS_REGULAR_EXPRESSION "conditions\\[0\\] \\(evening, sun out of view\\?\\) on .*hud.json: the condition expects the sun out of view, but the solar disc is open to the eye \\(visible fraction 1.000, 12.9 deg from the line of sight\\)"
  LABELS cli TIMEOUT 60)
add_test(NAME cli.study_bad_override
  COMMAND imphoton study ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_bad_study.json -o ${CMAKE_CURRENT_BINARY_DIR}/cli/bad_study)
set_tests_properties(cli.study_bad_override PROPERTIES
  PASS_REGULAR_EXPRESSION "hud_bad_study.json: conditions\\[0\\].set.\"objects\\[99\\].material\": index 99 is past the end \\(11 elements\\)"
  LABELS cli)
# The optics factors: 0.9 x 0.9 x (R + (1 - R)² R) at 64.5°, R = 12.0 % unpolarized, R_s = 23.0 %,
# R_p = 1.06 % (Fresnel, n = 1.52).
add_test(NAME cli.hud_describe COMMAND imphoton hud ${PROJECT_SOURCE_DIR}/data/hud/hud.json)
set_tests_properties(cli.hud_describe PROPERTIES
  PASS_REGULAR_EXPRESSION "\"magnification\": 5.11.*\"optics_factor_centre\": 0.3026.*\"optics_factor_centre_p\": 0.01699.*\"optics_factor_centre_s\": 0.3026.*\"optics_factor_centre_unpolarized\": 0.1737.*\"ghost_ratio_centre\": 0.593.*\"lcd\": \"s\".*\"verified\": true.*\"incidence_deg\": 64.5" LABELS cli)
# The optical figures over the eyebox: named eye points with their figures and units, a plot,
# a wedge that removes the ghost, and bad grids, IPDs and wedges as errors naming the flag or key.
add_test(NAME cli.hud_eyebox COMMAND imphoton hud ${PROJECT_SOURCE_DIR}/data/hud/hud.json
  --json ${CMAKE_CURRENT_BINARY_DIR}/cli/hud_eyebox.json --plot ${CMAKE_CURRENT_BINARY_DIR}/cli/hud_eyebox.png)
set_tests_properties(cli.hud_eyebox PROPERTIES
  PASS_REGULAR_EXPRESSION "\"across_eyebox\".*\"dynamic_distortion_max_mrad_per_10mm\".*\"eyebox\": \\[.*\"ghost_ratio\".*\"ghost_separation_arcmin\".*\"name\": \"UL1\".*\"virtual_image_distance_m\".*\"name\": \"CE5\"" LABELS cli)
add_test(NAME cli.hud_wedge_auto COMMAND imphoton hud ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_wedge_auto.json --eyebox-grid 1x1 --image-grid 3x3)
set_tests_properties(cli.hud_wedge_auto PROPERTIES
  PASS_REGULAR_EXPRESSION "\"ghost_separation_arcmin\": 0\\.[0-4].*\"model\": \"wedge\".*\"wedge_auto\": true" LABELS cli)
add_test(NAME cli.hud_bad_wedge COMMAND imphoton hud ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_bad_wedge.json)
set_tests_properties(cli.hud_bad_wedge PROPERTIES
  PASS_REGULAR_EXPRESSION "hud_bad_wedge.json: hud.windshield.wedge_mrad: -20.000 mrad makes the glass -7.709 mm thick at the windshield's top edge: the two surfaces would cross" LABELS cli)
add_test(NAME cli.hud_zero_grid COMMAND imphoton hud ${PROJECT_SOURCE_DIR}/data/hud/hud.json --eyebox-grid 0x3)
set_tests_properties(cli.hud_zero_grid PROPERTIES
  PASS_REGULAR_EXPRESSION "--eyebox-grid 0x3: each count must be in 1 \\.\\. 25" LABELS cli)
add_test(NAME cli.hud_huge_grid COMMAND imphoton hud ${PROJECT_SOURCE_DIR}/data/hud/hud.json --eyebox-grid 1000x1000)
set_tests_properties(cli.hud_huge_grid PROPERTIES
  PASS_REGULAR_EXPRESSION "--eyebox-grid 1000x1000: each count must be in 1 \\.\\. 25" LABELS cli)
add_test(NAME cli.hud_grid_syntax COMMAND imphoton hud ${PROJECT_SOURCE_DIR}/data/hud/hud.json --image-grid 9by5)
set_tests_properties(cli.hud_grid_syntax PROPERTIES
  PASS_REGULAR_EXPRESSION "--image-grid 9by5: must be COLUMNSxROWS, e.g. 3x3" LABELS cli)
add_test(NAME cli.hud_wide_ipd COMMAND imphoton hud ${PROJECT_SOURCE_DIR}/data/hud/hud.json --ipd 0.2)
set_tests_properties(cli.hud_wide_ipd PROPERTIES
  PASS_REGULAR_EXPRESSION "--ipd 0.200 m is wider than the eyebox \\(hud.eye.eyebox: 0.130 m wide\\): both eyes cannot be inside it" LABELS cli)

# The VTK module's filters in C++ pipelines.
if (IMPHOTON_VTK)
  add_executable(imphoton_vtk_tests vtk/filters_test.cpp)
  target_link_libraries(imphoton_vtk_tests PRIVATE Imphoton::ImphotonFilters imphoton_io
    imphoton_analysis imphoton_core VTK::FiltersSources VTK::IOGeometry VTK::CommonDataModel
    nlohmann_json::nlohmann_json OpenEXR::OpenEXR GTest::gtest_main)
  vtk_module_autoinit(TARGETS imphoton_vtk_tests MODULES Imphoton::ImphotonFilters
    VTK::FiltersSources VTK::IOGeometry)
  target_compile_definitions(imphoton_vtk_tests PRIVATE
    IMPHOTON_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/vtk/data" IMPHOTON_CLI="$<TARGET_FILE:imphoton>")
  add_dependencies(imphoton_vtk_tests imphoton)
  gtest_discover_tests(imphoton_vtk_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS vtk)
endif ()

# The Python wrapping under Debian's /usr/bin/python3 (ParaView's vtkmodules), from the build
# tree and from an install. (Not in a sanitizer build: Debian's python3 is not instrumented.)
if (IMPHOTON_VTK AND NOT IMPHOTON_SANITIZE)
  add_test(NAME python.pipeline COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_pipeline.py)
  set_tests_properties(python.pipeline PROPERTIES LABELS "vtk;python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${IMPHOTON_PYTHON_DESTINATION};IMPHOTON_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/vtk/data")
  add_test(NAME python.installed COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/installed_test.sh
    ${CMAKE_BINARY_DIR} ${IMPHOTON_PYTHON_DESTINATION} ${Python3_EXECUTABLE})
  set(installed_regex "installed imphoton: vtkImphotonRenderer, luminance")
  if (IMPHOTON_PARAVIEW_PLUGIN)
    string(APPEND installed_regex ".*installed plugin: ImphotonRenderer, 8 x 6")
  endif ()
  set_tests_properties(python.installed PROPERTIES LABELS "vtk;python"
    PASS_REGULAR_EXPRESSION "${installed_regex}")
endif ()

# The ParaView plugin in pvbatch (data only: no X needed), and the MPI phase split.
if (IMPHOTON_VTK AND IMPHOTON_PARAVIEW_PLUGIN)
  find_program(IMPHOTON_PVBATCH pvbatch)
  find_program(IMPHOTON_MPIRUN mpirun)
  if (IMPHOTON_PVBATCH)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/paraview)
    add_test(NAME paraview.plugin
      COMMAND ${IMPHOTON_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/paraview/plugin_test.py
              $<TARGET_FILE:ImphotonPlugin> ${CMAKE_CURRENT_BINARY_DIR}/paraview)
    set_tests_properties(paraview.plugin PROPERTIES LABELS "vtk;paraview"
      PASS_REGULAR_EXPRESSION "plugin luminance .* closed form .*saved .*plugin_luminance.vti")
  endif ()
  if (IMPHOTON_PVBATCH AND IMPHOTON_MPIRUN)
    add_test(NAME paraview.mpi_split
      COMMAND ${IMPHOTON_MPIRUN} -np 2 --oversubscribe ${IMPHOTON_PVBATCH}
              ${CMAKE_CURRENT_SOURCE_DIR}/paraview/mpi_test.py $<TARGET_FILE:ImphotonPlugin>)
    # CI runs as root; Open MPI refuses that unless told.
    set_tests_properties(paraview.mpi_split PROPERTIES LABELS "vtk;paraview;mpi"
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_plm=isolated;OMPI_MCA_btl_vader_single_copy_mechanism=none"
      PASS_REGULAR_EXPRESSION "mpi split: 2 ranks, phases per rank \\[4, 4\\]")
  endif ()
endif ()

if (IMPHOTON_VTK AND NOT IMPHOTON_SANITIZE)
  add_test(NAME python.readme_example COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/readme_example_test.sh
    ${PROJECT_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(python.readme_example PROPERTIES LABELS "vtk;python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${IMPHOTON_PYTHON_DESTINATION}"
    PASS_REGULAR_EXPRESSION "cd/m2")
endif ()

# The parsers under libFuzzer (ASan + UBSan), a bounded run in a clang build of their own;
# `tests/fuzz/run_fuzzers.sh SRC DIR SECONDS` runs them longer (the issue's 10-minute runs).
# One test builds, three fuzz side by side with the rest of the suite; the build is the
# suite's longest step, so its COST puts it first in the queue of a fresh tree (ctest starts
# the costliest tests first, and a fresh tree has no timings of its own yet).
find_program(IMPHOTON_CLANGXX clang++)
if (IMPHOTON_CLANGXX AND NOT IMPHOTON_SANITIZE)
  set(IMPHOTON_FUZZ_DIR ${CMAKE_BINARY_DIR}/fuzz-build)
  add_test(NAME fuzz.build
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzers.sh ${PROJECT_SOURCE_DIR} ${IMPHOTON_FUZZ_DIR} 0)
  set_tests_properties(fuzz.build PROPERTIES LABELS fuzz TIMEOUT 1200 COST 10000
    FIXTURES_SETUP fuzz_build PASS_REGULAR_EXPRESSION "fuzz targets built")
  foreach (fuzzer scene_json exr photometry)
    add_test(NAME fuzz.${fuzzer}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzers.sh ${PROJECT_SOURCE_DIR} ${IMPHOTON_FUZZ_DIR} 30 ${fuzzer})
    set_tests_properties(fuzz.${fuzzer} PROPERTIES LABELS fuzz TIMEOUT 600 COST 5000
      FIXTURES_REQUIRED fuzz_build ENVIRONMENT IMPHOTON_FUZZ_BUILT=1
      PASS_REGULAR_EXPRESSION "fuzz_${fuzzer}: .*no crash")
  endforeach ()
endif ()

# The analysis commands on an EXR that carries no luminance (only a depth channel).
add_test(NAME cli.glare_no_luminance COMMAND imphoton glare ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/depth_only.exr)
set_tests_properties(cli.glare_no_luminance PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "imphoton: error: .*depth_only.exr: has no Y channel \\(nor R, G, B to compute it from\\)")
add_test(NAME cli.contrast_no_luminance COMMAND imphoton contrast ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/depth_only.exr
  --target ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/depth_only.exr --background ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/depth_only.exr)
set_tests_properties(cli.contrast_no_luminance PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "imphoton: error: .*depth_only.exr: has no Y channel \\(nor R, G, B to compute it from\\)")

# Bit-identical images: a fixed list of renders against the digests recorded before a change
# that must not alter them (scripts/image_digests.sh records them).
add_executable(imphoton_digest_tests cli/image_digest_test.cpp)
target_link_libraries(imphoton_digest_tests PRIVATE imphoton_io GTest::gtest_main imphoton_test_warnings)
target_include_directories(imphoton_digest_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(imphoton_digest_tests PRIVATE IMPHOTON_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  IMPHOTON_CLI="$<TARGET_FILE:imphoton>"
  IMPHOTON_DIGESTS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/baselines/image_digests.tsv")
if (IMPHOTON_VTK)
  target_compile_definitions(imphoton_digest_tests PRIVATE IMPHOTON_HAVE_VTK_READERS)
endif ()
add_dependencies(imphoton_digest_tests imphoton)
gtest_discover_tests(imphoton_digest_tests DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
                     PROPERTIES LABELS digest)

# MPI and the VTK layer are optional at build time. Only two files of the command line depend on
# them (apps/CMakeLists.txt): its variant without either, imphoton_nompi, is built beside the
# program and tested on what differs — the launcher it does not have, the mesh files it cannot
# read, and its images, bit for bit the recorded ones — instead of a second tree building and
# testing everything again. A configure of such a tree checks that CMake needs neither.
if (TARGET imphoton_nompi)
  set(nompi_tmp ${CMAKE_CURRENT_BINARY_DIR}/nompi)
  file(MAKE_DIRECTORY ${nompi_tmp})
  # TMPDIR: the CLI tests write their images to the temporary folder; these must not meet the
  # same tests' files of the shipped program when both run at once.
  set(nompi_env "IMPHOTON_CLI=$<TARGET_FILE:imphoton_nompi>;IMPHOTON_CLI_WITHOUT_VTK=1;TMPDIR=${nompi_tmp}")
  add_test(NAME nompi.digests COMMAND imphoton_digest_tests
    "--gtest_filter=*cornell_json*:*glass_sphere_json_cpim:*mirror_room_json_pm:*hud_hud_json*:*env_night_json*")
  add_test(NAME nompi.analytic_and_resume COMMAND imphoton_cli_tests
    "--gtest_filter=AnalyticCli.PointSourceOverPlane:AnalyticCli.PlaneUnderUniformSky:*ResumeCli*")
  set_tests_properties(nompi.digests nompi.analytic_and_resume PROPERTIES LABELS "nompi;cli"
    ENVIRONMENT "${nompi_env}" FAIL_REGULAR_EXPRESSION "\\[  FAILED  \\]|YOU HAVE 0 ENABLED|0 tests from 0")
  # The commands that deal their work to a team of processes, with a team of one.
  add_test(NAME nompi.validate
    COMMAND imphoton_nompi validate --time 0.5 --method pt --method cpim --case "point source")
  set_tests_properties(nompi.validate PROPERTIES LABELS "nompi;cli"
    PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed, 0 failed")
  add_test(NAME nompi.study
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_test.sh $<TARGET_FILE:imphoton_nompi>
            ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/hud_night_study.json ${nompi_tmp}/study)
  set_tests_properties(nompi.study PROPERTIES LABELS "nompi;cli" TIMEOUT 120
    PASS_REGULAR_EXPRESSION "study test passed")
  add_test(NAME nompi.mesh_files_refused
    COMMAND imphoton_nompi render ${CMAKE_CURRENT_SOURCE_DIR}/vtk/data/point_plane_obj.json -o ${nompi_tmp}/mesh.exr --quiet)
  set_tests_properties(nompi.mesh_files_refused PROPERTIES LABELS "nompi;cli"
    PASS_REGULAR_EXPRESSION "point_plane_obj.json: objects\\[[0-9]+\\].mesh: mesh files need the VTK readers, which this build lacks")
  if (IMPHOTON_CLI_MPIRUN)
    # Under a launcher it warns and runs the command on its own. (Each process does; mpirun
    # does not always pass on the output of a process that ends after the first.)
    add_test(NAME nompi.mpirun_warns
      COMMAND ${IMPHOTON_CLI_MPIRUN} -np 2 --oversubscribe $<TARGET_FILE:imphoton_nompi> sun
              --lat 48 --lon 11 --time 2026-06-21T12:00:00Z)
    set_tests_properties(nompi.mpirun_warns PROPERTIES LABELS "nompi;cli;mpi" ENVIRONMENT "${IMPHOTON_MPI_ENV}"
      PASS_REGULAR_EXPRESSION "this build has no MPI .*every process runs the whole command on its own.*zenith_deg")
  endif ()
  add_test(NAME nompi.configure
    COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${nompi_tmp}/tree -DIMPHOTON_MPI=OFF -DIMPHOTON_VTK=OFF
            -DCMAKE_BUILD_TYPE=Release)
  set_tests_properties(nompi.configure PROPERTIES LABELS nompi
    PASS_REGULAR_EXPRESSION "Build files have been written")
endif ()

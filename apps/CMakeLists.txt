# The command line. Only two of its files depend on the build's options (MPI, the VTK
# readers): the rest is compiled once into an object library that both the shipped program and
# the test suite's variant without MPI and VTK link.
add_library(imphoton_cli_common OBJECT
  imphoton/main.cpp
  imphoton/render_command.cpp
  imphoton/convergence_command.cpp
  imphoton/sun_command.cpp
  imphoton/glare_command.cpp
  imphoton/contrast_command.cpp
  imphoton/falsecolor_command.cpp
  imphoton/report_command.cpp
  imphoton/validate_command.cpp
  imphoton/hud_command.cpp
  imphoton/hud_plot.cpp
  imphoton/progress.cpp
  imphoton/interrupt.cpp
  imphoton/study_command.cpp
  imphoton/sunload_command.cpp)
set(IMPHOTON_CLI_LIBS imphoton_sun imphoton_study imphoton_scenefile imphoton_io imphoton_sky
  imphoton_analysis CLI11::CLI11 nlohmann_json::nlohmann_json imphoton_warnings)
target_link_libraries(imphoton_cli_common PRIVATE ${IMPHOTON_CLI_LIBS})
# CLI11 alone costs each file that includes it 7 s: in batches of eight (IMPHOTON_UNITY).
set_target_properties(imphoton_cli_common PROPERTIES UNITY_BUILD ${IMPHOTON_UNITY} UNITY_BUILD_BATCH_SIZE 8)
# The default case list of 'imphoton validate' is the repository's.
target_compile_definitions(imphoton_cli_common PRIVATE
  IMPHOTON_VALIDATION_CASES="${PROJECT_SOURCE_DIR}/data/validation/cases.json")

# The files whose code depends on the options: MPI (mpi_session) and the mesh readers
# (cli_support).
set(IMPHOTON_CLI_OPTION_SOURCES imphoton/cli_support.cpp imphoton/mpi_session.cpp)

add_executable(imphoton ${IMPHOTON_CLI_OPTION_SOURCES})
target_link_libraries(imphoton PRIVATE imphoton_cli_common ${IMPHOTON_CLI_LIBS})
if (IMPHOTON_VTK)
  target_link_libraries(imphoton PRIVATE imphoton_vtk_meshio)
  target_compile_definitions(imphoton PRIVATE IMPHOTON_HAVE_VTK=1)
endif ()
# MPI, when CMake finds it (Open MPI comes with ParaView's packages): the ranks of an mpirun
# share the work of validate. -DIMPHOTON_MPI=OFF builds without it.
option(IMPHOTON_MPI "Build the command line with MPI when it is found" ON)
if (IMPHOTON_MPI)
  find_package(MPI QUIET COMPONENTS C)
  if (MPI_C_FOUND)
    target_link_libraries(imphoton PRIVATE MPI::MPI_C)
    target_compile_definitions(imphoton PRIVATE IMPHOTON_HAVE_MPI=1)
  endif ()
endif ()
# For the tests: whether the command line can run under mpirun.
set(IMPHOTON_CLI_HAS_MPI ${MPI_C_FOUND} CACHE INTERNAL "the imphoton CLI is built with MPI")

# The same command line without MPI and without the VTK readers, for the tests that prove both
# optional (tests/CMakeLists.txt, label 'nompi'): what a -DIMPHOTON_MPI=OFF -DIMPHOTON_VTK=OFF
# build would ship, built from the two files that differ instead of from a second tree.
if (IMPHOTON_TESTS AND (IMPHOTON_CLI_HAS_MPI OR IMPHOTON_VTK))
  add_executable(imphoton_nompi ${IMPHOTON_CLI_OPTION_SOURCES})
  target_link_libraries(imphoton_nompi PRIVATE imphoton_cli_common ${IMPHOTON_CLI_LIBS})
endif ()

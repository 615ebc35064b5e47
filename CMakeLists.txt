cmake_minimum_required(VERSION 3.20)
# C is needed as soon as VTK pulls in its MPI-aware components (FindMPI's C component).
project(imphoton VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(IMPHOTON_VTK "Build the VTK layer (mesh readers, VTK module) against ParaView's VTK" ON)
option(IMPHOTON_BENCH "Build the Google Benchmark programs" OFF)
option(IMPHOTON_TESTS "Build the test suite" ON)
option(IMPHOTON_WERROR "Treat warnings as errors" OFF)
option(IMPHOTON_FUZZ "Build the libFuzzer targets (clang; ASan + UBSan everywhere)" OFF)
option(IMPHOTON_SANITIZE "Build everything with ASan + UBSan (the 'asan' preset)" OFF)
# The libraries and the command line compile eight sources per compiler run: their headers
# (Embree's, TBB's, CLI11's above all) are parsed once per batch, which halves a fresh build.
# An edit recompiles its batch. -DIMPHOTON_UNITY=OFF compiles file by file.
option(IMPHOTON_UNITY "Compile the libraries and the command line in batches of eight sources" ON)

# Warnings live in one INTERFACE target that every project target links (pbrt's habit).
add_library(imphoton_warnings INTERFACE)
target_compile_options(imphoton_warnings INTERFACE -Wall -Wextra -Wdouble-promotion)
# sqrt and friends need not set errno: lets GCC inline them. Not -ffast-math: the NaN/Inf
# guards rely on IEEE semantics.
add_compile_options(-fno-math-errno)
if (IMPHOTON_WERROR)
  target_compile_options(imphoton_warnings INTERFACE -Werror)
endif ()

if (IMPHOTON_FUZZ)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "IMPHOTON_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
  endif ()
  # Coverage for libFuzzer in every library; the fuzz executables add the fuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif ()
if (IMPHOTON_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif ()

find_package(TBB REQUIRED CONFIG)
find_package(embree 3.13 REQUIRED CONFIG)
find_package(OpenEXR 3.1 REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# Debian ships only a Find module for GeographicLib, off the default path, without a target:
# wrap it.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
if (NOT TARGET GeographicLib::GeographicLib)
  add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
  target_include_directories(GeographicLib::GeographicLib INTERFACE ${GeographicLib_INCLUDE_DIRS})
  target_link_libraries(GeographicLib::GeographicLib INTERFACE ${GeographicLib_LIBRARIES})
endif ()

if (IMPHOTON_VTK)
  # ParaView 5.11 bundles VTK 9.2; its CMake package lives beside ParaView's.
  if (NOT VTK_DIR AND EXISTS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
    set(VTK_DIR /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
  endif ()
  # Debian's /usr/bin/python3, whose vtkmodules are ParaView's (a python3 earlier on PATH may
  # have no VTK); found
  # before VTK, whose Python target links Python3::Module.
  if (NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with ParaView's vtkmodules")
  endif ()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development)
  find_package(VTK 9.1 COMPONENTS CommonCore CommonDataModel CommonExecutionModel FiltersCore
               FiltersGeometry FiltersSources IOGeometry IOPLY IOXML ParallelCore RenderingCore Python
               WrappingPythonCore)
  # ParaView's server-manager layer for the plugin, found here so that its imported targets
  # (VTK::mpi and MPI::MPI_C among them) are visible in every directory. It needs MPI's and
  # a few libraries' -dev packages (scripts/deps.sh); components keep Qt out (find_package(ParaView) without components wants Qt5's CMake files).
  find_package(ParaView QUIET COMPONENTS RemotingCore RemotingServerManager)
  if (NOT DEFINED IMPHOTON_PARAVIEW_PLUGIN)
    set(IMPHOTON_PARAVIEW_PLUGIN ${ParaView_FOUND})
  endif ()
  option(IMPHOTON_PARAVIEW_PLUGIN "Build the ParaView plugin (default: on when ParaView is found)"
         ${IMPHOTON_PARAVIEW_PLUGIN})
  if (IMPHOTON_PARAVIEW_PLUGIN AND NOT ParaView_FOUND)
    message(FATAL_ERROR "IMPHOTON_PARAVIEW_PLUGIN is on but ParaView was not found "
                        "(install paraview-dev python3-paraview libopenmpi-dev)")
  endif ()
  if (NOT VTK_FOUND)
    message(WARNING "VTK not found: mesh files (OBJ/STL/PLY/VTP) will not be readable. "
                    "Install paraview-dev python3-paraview or pass -DIMPHOTON_VTK=OFF.")
    set(IMPHOTON_VTK OFF)
  endif ()
endif ()

add_subdirectory(lib)
if (IMPHOTON_VTK)
  add_subdirectory(vtkmodule)
endif ()
add_subdirectory(apps)

if (IMPHOTON_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(tests/layers)
endif ()
if (IMPHOTON_BENCH)
  add_subdirectory(tests/bench)
endif ()
if (IMPHOTON_FUZZ)
  add_subdirectory(tests/fuzz)
endif ()

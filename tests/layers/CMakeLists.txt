# The layers as the build enforces them (lib/CMakeLists.txt): a file of a layer that includes a
# header of a layer above it does not compile. Each probe is a file compiled as part of one
# layer (with its include folders only); the tests build them and read the compiler's answer.
foreach (probe core_includes_render:imphoton_base integrators_includes_cpim:imphoton_integrators
               render_includes_below:imphoton_render)
  string(REPLACE ":" ";" parts ${probe})
  list(GET parts 0 name)
  list(GET parts 1 layer)
  add_library(layer_probe_${name} OBJECT EXCLUDE_FROM_ALL ${name}.cpp)
  target_link_libraries(layer_probe_${name} PRIVATE ${layer})
  add_test(NAME layers.${name}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layer_probe_${name})
endforeach ()
set_tests_properties(layers.core_includes_render PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "core_includes_render.cpp:3:[0-9]+: fatal error: imphoton/render/film.h: No such file or directory")
set_tests_properties(layers.integrators_includes_cpim PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "integrators_includes_cpim.cpp:2:[0-9]+: fatal error: imphoton/integrators/cpim/cpim.h: No such file or directory")
set_tests_properties(layers.render_includes_below PROPERTIES LABELS unit
  FAIL_REGULAR_EXPRESSION "error")

include(GoogleTest)

# stiffx_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable whose tests are
# registered individually with ctest.
function(stiffx_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  stiffx_target_defaults(${name})
  target_compile_definitions(${name} PRIVATE STIFFX_SOURCE_DIR="${STIFFX_ROOT}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

# Test folders mirror the source tree.
foreach(module core fem meshes analytic crossval)
  add_subdirectory(${module})
endforeach()

# The include graph against docs/architecture.md (needs nothing but the source tree).
add_subdirectory(architecture)

# The Python module's pytest files (tests/python/), when the module is built.
if(TARGET stiffx_python)
  add_subdirectory(python)
endif()

# The bad-input corpus: every file refused with its expected file:line:field (tests/bad_inputs/).
add_subdirectory(bad_inputs)

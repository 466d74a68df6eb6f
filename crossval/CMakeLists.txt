# The crossval module: one static library per layer of docs/architecture.md ("crossval layers"),
# read from that table, so that the linker enforces the layers as tests/architecture does for
# the includes: a layer links only the layers its row allows, and a call upward does not link.
# The only module where fem/ and analytic/ meet. `stiffx::crossval` is every layer but app.
include(${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)
stiffx_crossval_layers(${STIFFX_ROOT}/docs/architecture.md _layers)
target_link_libraries(stiffx_crossval_data PRIVATE stiffx_version)  # sweep_digest.cpp

add_library(stiffx_crossval INTERFACE)
add_library(stiffx::crossval ALIAS stiffx_crossval)
foreach(_layer ${_layers})
  if(NOT _layer STREQUAL "app")
    target_link_libraries(stiffx_crossval INTERFACE stiffx_crossval_${_layer})
  endif()
endforeach()

add_executable(stiffx ${STIFFX_CROSSVAL_APP_SOURCES})
target_link_libraries(stiffx PRIVATE stiffx::crossval CLI11::CLI11)
stiffx_target_defaults(stiffx)
target_compile_definitions(stiffx PRIVATE STIFFX_SOURCE_DIR="${STIFFX_ROOT}")

# `cmake --install <build> [--prefix P] [--component stiffx]` installs the CLI as P/bin/stiffx
# (tests/crossval/apps/cli_test.cpp installs it into a temporary prefix and runs --version).
include(GNUInstallDirs)
install(TARGETS stiffx RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT stiffx)

# stiffx_fem: every .cpp under fem/ (one element type per file; new files are picked up on build).
file(GLOB_RECURSE STIFFX_FEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER STIFFX_FEM_SOURCES EXCLUDE REGEX ".*/apps/.*")
add_library(stiffx_fem ${STIFFX_FEM_SOURCES})
add_library(stiffx::fem ALIAS stiffx_fem)
target_link_libraries(stiffx_fem PUBLIC stiffx::core Eigen3::Eigen stiffx::cholmod Threads::Threads
                      Spectra::Spectra
                      ${VTK_LIBRARIES})
stiffx_target_defaults(stiffx_fem)

# The beam examples: FE against closed forms for textbook structures (a table on stdout).
add_executable(stiffx_beam_examples apps/beam_examples.cpp)
target_link_libraries(stiffx_beam_examples PRIVATE stiffx::fem)
stiffx_target_defaults(stiffx_beam_examples)

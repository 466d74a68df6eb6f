# stiffx_analytic: screw-theory stiffness. Depends on core/ only — never on fem/.
file(GLOB_RECURSE STIFFX_ANALYTIC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(STIFFX_ANALYTIC_SOURCES)
  add_library(stiffx_analytic ${STIFFX_ANALYTIC_SOURCES})
  add_library(stiffx::analytic ALIAS stiffx_analytic)
  target_link_libraries(stiffx_analytic PUBLIC stiffx::core Eigen3::Eigen)
  stiffx_target_defaults(stiffx_analytic)
endif()

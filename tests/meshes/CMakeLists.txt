# meshes_tests: gmsh front end. solid_tests: solid FE on real gmsh meshes (cantilever convergence,
# couplings, CalculiX cross-check); it links fem and meshes, which only tests may do.
stiffx_add_test(meshes_tests SOURCES meshes_test.cpp LIBS stiffx::meshes)
file(GLOB _solid_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solid_*_test.cpp)
if(_solid_sources AND TARGET stiffx_fem)
  stiffx_add_test(solid_tests SOURCES ${_solid_sources} LIBS stiffx::meshes stiffx::fem)
endif()

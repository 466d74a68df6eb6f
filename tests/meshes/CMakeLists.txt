# meshes_tests: the gmsh front end. solid_tests: solid FE on real gmsh meshes (couplings,
# CalculiX cross-check, clamped-end study); they link fem and meshes, which only tests may do.
# solid_heavy_tests (label `heavy`, skipped by the ASan pass): the mesh-convergence study.
stiffx_add_test(meshes_tests SOURCES meshes_test.cpp LIBS stiffx::meshes)
if(TARGET stiffx_fem)
  file(GLOB _solid_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solid_*_test.cpp)
  list(FILTER _solid_sources EXCLUDE REGEX ".*_heavy_test\\.cpp$")
  file(GLOB _heavy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solid_*_heavy_test.cpp)
  if(_solid_sources)
    stiffx_add_test(solid_tests SOURCES ${_solid_sources} LIBS stiffx::meshes stiffx::fem)
  endif()
  if(_heavy_sources)
    add_executable(solid_heavy_tests ${_heavy_sources})
    target_link_libraries(solid_heavy_tests PRIVATE stiffx::meshes stiffx::fem GTest::gtest
                                                    GTest::gtest_main)
    stiffx_target_defaults(solid_heavy_tests)
    target_compile_definitions(solid_heavy_tests PRIVATE STIFFX_SOURCE_DIR="${STIFFX_ROOT}")
    gtest_discover_tests(solid_heavy_tests DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 900 LABELS heavy)
  endif()
endif()

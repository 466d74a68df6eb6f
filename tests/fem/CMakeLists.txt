file(GLOB_RECURSE _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(_sources)
  stiffx_add_test(fem_tests SOURCES ${_sources} LIBS stiffx::fem)
endif()

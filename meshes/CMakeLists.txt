# stiffx_meshes: link geometry → gmsh (OpenCASCADE) → plain mesh data. Depends on core only (never
# on fem/); crossval/ turns the plain data into an FE model.
file(GLOB STIFFX_MESHES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stiffx_meshes ${STIFFX_MESHES_SOURCES})
add_library(stiffx::meshes ALIAS stiffx_meshes)
target_link_libraries(stiffx_meshes PUBLIC stiffx::core PRIVATE stiffx::gmsh)
stiffx_target_defaults(stiffx_meshes)

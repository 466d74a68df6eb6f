add_library(stiffx_core spatial.cpp section.cpp tet10_reference.cpp)
add_library(stiffx::core ALIAS stiffx_core)
target_link_libraries(stiffx_core PUBLIC Eigen3::Eigen)
stiffx_target_defaults(stiffx_core)

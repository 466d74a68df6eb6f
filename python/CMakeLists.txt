# The Python module `stiffx` (docs/architecture.md, "Modules": python): a thin pybind11 layer
# over crossval/, built only when pybind11 is found (top-level CMakeLists.txt).
pybind11_add_module(stiffx_python MODULE stiffx_module.cpp)
set_target_properties(stiffx_python PROPERTIES OUTPUT_NAME stiffx)
target_link_libraries(stiffx_python PRIVATE stiffx::crossval)
stiffx_target_defaults(stiffx_python)

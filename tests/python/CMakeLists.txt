# The Python module's tests (pytest), one CTest per file, label `python`: run with Debian's
# interpreter on the module just built (PYTHONPATH) and the CLI as the reference (STIFFX_BIN);
# nothing is written into the source tree (no .pyc, no pytest cache).
file(GLOB _py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_f ${_py_tests})
  get_filename_component(_name ${_f} NAME_WE)
  add_test(NAME python.${_name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_f}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${_name} PROPERTIES
    LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=$<TARGET_FILE_DIR:stiffx_python>;STIFFX_BIN=$<TARGET_FILE:stiffx>;STIFFX_SOURCE_DIR=${STIFFX_ROOT}")
endforeach()

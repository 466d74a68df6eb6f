# crossval tests: loader errors, model agreement, CLI behaviour, VTK read-back, report rendering.
# Test folders mirror crossval/'s layers: builders/, stages/, output/ (writers), apps/ (the CLI);
# schema/ is its own executable below; the data layer's tests stay at this level.
find_program(STIFFX_XMLLINT xmllint REQUIRED)  # libxml2-utils (scripts/setup.sh)
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/builders/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stages/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/output/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/apps/*_test.cpp)
list(FILTER _sources EXCLUDE REGEX ".*_heavy_test\\.cpp$")
stiffx_add_test(crossval_tests SOURCES ${_sources} LIBS stiffx::crossval)

# crossval_heavy_tests (label `heavy`: excluded from the ASan pass, run in the release pass):
# solid-model outputs against ccx and VTK, and a run with the convergence study.
file(GLOB _heavy_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_heavy_test.cpp)
add_executable(crossval_heavy_tests ${_heavy_sources})
target_link_libraries(crossval_heavy_tests PRIVATE stiffx::crossval GTest::gtest GTest::gtest_main)
stiffx_target_defaults(crossval_heavy_tests)
target_compile_definitions(crossval_heavy_tests PRIVATE STIFFX_SOURCE_DIR="${STIFFX_ROOT}"
                                                    STIFFX_BIN="$<TARGET_FILE:stiffx>")
add_dependencies(crossval_heavy_tests stiffx)
gtest_discover_tests(crossval_heavy_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 LABELS heavy)
add_dependencies(crossval_tests stiffx)
target_compile_definitions(
  crossval_tests PRIVATE STIFFX_BIN="$<TARGET_FILE:stiffx>" STIFFX_CMAKE="${CMAKE_COMMAND}"
                         STIFFX_XMLLINT="${STIFFX_XMLLINT}"
                         STIFFX_BUILD_DIR="${CMAKE_BINARY_DIR}")

# Every case in cases/ is checked at the quick mesh level (this is how CI gates on the cases).
file(GLOB _cases CONFIGURE_DEPENDS ${STIFFX_ROOT}/cases/*.yaml)
foreach(_case ${_cases})
  get_filename_component(_name ${_case} NAME_WE)
  add_test(NAME case_check.${_name}
           COMMAND stiffx check ${_case} --mesh quick
                   --junit ${CMAKE_CURRENT_BINARY_DIR}/junit_${_name}.xml)
  set_tests_properties(case_check.${_name} PROPERTIES TIMEOUT 300 LABELS case
                       FIXTURES_SETUP junit_${_name})
  # The JUnit file that check wrote validates against the Jenkins JUnit schema (its source is
  # named in tests/data/junit/junit.xsd); xmllint exits non-zero on any violation.
  add_test(NAME junit_schema.${_name}
           COMMAND ${STIFFX_XMLLINT} --noout --schema ${STIFFX_ROOT}/tests/data/junit/junit.xsd
                   ${CMAKE_CURRENT_BINARY_DIR}/junit_${_name}.xml)
  set_tests_properties(junit_schema.${_name} PROPERTIES LABELS case FIXTURES_REQUIRED junit_${_name})
endforeach()

# Every case with a sweep: block runs its sweeps and their checks of the papers' claims.
foreach(_case ${_cases})
  file(STRINGS ${_case} _sweep_lines REGEX "^sweep:")
  if(_sweep_lines)
    get_filename_component(_name ${_case} NAME_WE)
    add_test(NAME sweep_check.${_name}
             COMMAND stiffx sweep ${_case} --out ${CMAKE_CURRENT_BINARY_DIR}/sweeps)
    set_tests_properties(sweep_check.${_name} PROPERTIES TIMEOUT 300 LABELS case)
  endif()
endforeach()

# report.html renders in headless Chromium without console errors (skipped if chromium is absent
# only when STIFFX_SKIP_HEAVY is set; otherwise a missing chromium fails the test).
add_test(NAME report_html_renders_in_headless_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_report.sh $<TARGET_FILE:stiffx>
                 ${STIFFX_ROOT}/cases/zhang2018_2rpu2spr_home.yaml ${CMAKE_CURRENT_BINARY_DIR}/render)
set_tests_properties(report_html_renders_in_headless_chromium PROPERTIES TIMEOUT 120 LABELS heavy)

# The schema's tests (tests/crossval/schema/, mirroring crossval/schema/): the key declarations
# against the document, and the refusals of each block.
file(GLOB _schema_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schema/*_test.cpp)
stiffx_add_test(crossval_schema_tests SOURCES ${_schema_sources} LIBS stiffx::crossval)

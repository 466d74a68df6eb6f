# architecture_tests: the include graph of the source tree against the layer tables of
# docs/architecture.md (modules, and crossval's internal layers).
stiffx_add_test(architecture_tests SOURCES layering_test.cpp LIBS)

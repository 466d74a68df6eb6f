stiffx_add_test(core_tests SOURCES spatial_test.cpp section_test.cpp tet10_reference_test.cpp LIBS
                stiffx::core)

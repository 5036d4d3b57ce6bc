pasim_add_plugin(turbulence environment SOURCES turbulence.cpp)
pasim_add_plugin_test(SOURCES turbulence.cpp test/turbulence_test.cpp)

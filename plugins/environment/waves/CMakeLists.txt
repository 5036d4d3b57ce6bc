pasim_add_plugin(waves environment SOURCES waves.cpp)
pasim_add_plugin_test(SOURCES waves.cpp test/waves_test.cpp)

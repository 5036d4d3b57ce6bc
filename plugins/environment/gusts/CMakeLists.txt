pasim_add_plugin(gusts environment SOURCES gusts.cpp)
pasim_add_plugin_test(SOURCES gusts.cpp test/gusts_test.cpp test/gust_at_sail_test.cpp)

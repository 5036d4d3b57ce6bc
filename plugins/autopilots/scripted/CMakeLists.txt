pasim_add_plugin(scripted autopilot SOURCES scripted.cpp LIBRARIES pasim_physics)
pasim_add_plugin_test(SOURCES scripted.cpp test/scripted_test.cpp)

pasim_add_plugin(pid autopilot SOURCES pid.cpp LIBRARIES pasim_control_support)
pasim_add_plugin_test(SOURCES pid.cpp test/pid_test.cpp test/pid_simulation_test.cpp)

pasim_add_plugin(wind_field environment SOURCES wind_field.cpp LIBRARIES pasim_physics)
pasim_add_plugin_test(SOURCES wind_field.cpp test/wind_field_test.cpp)

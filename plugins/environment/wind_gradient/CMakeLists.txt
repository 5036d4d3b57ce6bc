pasim_add_plugin(wind_gradient environment SOURCES wind_gradient.cpp)
pasim_add_plugin_test(SOURCES wind_gradient.cpp test/wind_gradient_test.cpp)

# The benchmark of the wind plugins, tests/bench/environment_wind_bench.cpp (ns per
# sample). It compiles the sources of gusts, turbulence, wind_field and this plugin, so
# it is declared here, after them (folders are added in alphabetical order), when all
# four are built; tests/bench/CMakeLists.txt may take it over (add this file and the
# four sources to pasim_environment_bench there: it has no main of its own).
if(PASIM_BUILD_TESTS)
  find_package(benchmark QUIET)
endif()
if(PASIM_BUILD_TESTS AND benchmark_FOUND AND TARGET pasim_plugin_environment_gusts AND TARGET pasim_plugin_environment_turbulence
   AND TARGET pasim_plugin_environment_wind_field AND NOT TARGET pasim_environment_wind_bench)
  set(wind ${PROJECT_SOURCE_DIR}/plugins/environment)
  add_executable(pasim_environment_wind_bench ${PROJECT_SOURCE_DIR}/tests/bench/environment_wind_bench.cpp
    ${wind}/gusts/gusts.cpp ${wind}/turbulence/turbulence.cpp ${wind}/wind_field/wind_field.cpp
    ${wind}/wind_gradient/wind_gradient.cpp)
  target_include_directories(pasim_environment_wind_bench PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
  target_link_libraries(pasim_environment_wind_bench PRIVATE pasim_core pasim_physics benchmark::benchmark_main pasim_warnings)
  set_target_properties(pasim_environment_wind_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  # ctest runs it once, briefly, like the other benchmarks.
  add_test(NAME bench.environment_wind_smoke COMMAND pasim_environment_wind_bench --benchmark_min_time=0.001)
endif()

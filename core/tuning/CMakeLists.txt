# libpasim_tuning: controller tuning on simulated runs (thesis 3.5.6; docs/tuning.md):
# the cost of a candidate's run with the capsize penalty, Differential Evolution
# through pagmo2 (Debian libpagmo-dev 2.18, with TBB and Boost.Serialization), and the
# Ziegler-Nichols ultimate-gain search.
find_package(pagmo REQUIRED CONFIG)
add_library(pasim_tuning STATIC src/cost.cpp src/loop_evaluator.cpp src/differential_evolution.cpp
  src/ziegler_nichols.cpp src/tune_loop.cpp)
target_include_directories(pasim_tuning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pasim_tuning
  PUBLIC pasim_host
  PRIVATE pasim_vpp Pagmo::pagmo fmt::fmt pasim_warnings)

add_executable(pasim pasim.cpp linearise_command.cpp tune_pid_command.cpp)
target_link_libraries(pasim PRIVATE pasim_host pasim_vpp pasim_tuning CLI11::CLI11 pasim_warnings)
target_compile_definitions(pasim PRIVATE PASIM_VERSION="${PROJECT_VERSION}")
install(TARGETS pasim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

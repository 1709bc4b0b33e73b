# sandbox/cli: the `sandbox` program: one command line (CLI11) over every command of the layers below.
# rasp_cli_commands bundles the command libraries for the program and the tests.
add_library(rasp_cli_commands INTERFACE)
target_link_libraries(rasp_cli_commands INTERFACE rasp_run rasp_diagnose rasp_sweep rasp_compare rasp_track)
add_executable(sandbox main.cpp)
target_link_libraries(sandbox PRIVATE rasp_cli_commands)
# The README calls build/sandbox
set_target_properties(sandbox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# sandbox/cli: the `sandbox` program: one command line (CLI11) over every command of the layers below.
# Only this folder includes CLI11: the layers below take plain options structs.
find_package(CLI11 REQUIRED)
# rasp_cli: the command line without main(), so that the tests parse command lines without spawning.
add_library(rasp_cli STATIC
  command_line.cpp
  compare_options.cpp
  diagnose_options.cpp
  liggghts_options.cpp
  make_cutter_options.cpp
  render_options.cpp
  run_options.cpp
  shared_options.cpp
  sweep_options.cpp
  track_options.cpp
  command_line.h
  command_options.h
)
target_link_libraries(rasp_cli PUBLIC rasp_run rasp_diagnose rasp_sweep rasp_compare rasp_track rasp_interop PRIVATE CLI11::CLI11)
add_executable(sandbox main.cpp)
target_link_libraries(sandbox PRIVATE rasp_cli)
# The README calls build/sandbox
set_target_properties(sandbox PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# CLI11 and nlohmann's json are large header-only libraries that every file here includes: parsed once.
target_precompile_headers(rasp_cli PRIVATE <CLI/CLI.hpp> ${PROJECT_SOURCE_DIR}/sandbox/core/json.h)

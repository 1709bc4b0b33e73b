# sandbox/core: Primitives every layer uses: vector types, errors, atomic files, YAML reading with key paths, JSON, thread shares.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_core STATIC
  atomic_file.cpp
  json.cpp
  subprocess.cpp
  yaml_reader.cpp
  atomic_file.h
  build_info.h
  binary_blob.h
  errors.h
  json.h
  json_fwd.h
  parallel_loop.h
  subprocess.h
  time_format.h
  types.h
  yaml_reader.h
)
target_link_libraries(rasp_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
# Every header is included from the repository root ("sandbox/core/types.h", "render/image/image.h").
target_include_directories(rasp_core PUBLIC ${PROJECT_SOURCE_DIR})
# The version and source path live in one generated file (build_info.h), not in compile definitions,
# so that a new commit recompiles one file instead of every file of every layer.
configure_file(build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)
target_sources(rasp_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)

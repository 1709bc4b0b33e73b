# sandbox/run: `sandbox run` and `check`: one scene from YAML to a run folder, restart/resume, the bed cache.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_run STATIC
  bed_cache.cpp
  run_command.cpp
  bed_cache.h
  run_command.h
)
target_link_libraries(rasp_run PUBLIC rasp_output rasp_frames)

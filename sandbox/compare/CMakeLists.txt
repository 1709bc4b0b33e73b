# sandbox/compare: `sandbox compare`: designs run on the same bed, metric changes with intervals.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_compare STATIC
  compare_command.cpp
  compare_command.h
)
target_link_libraries(rasp_compare PUBLIC rasp_run rasp_stats)

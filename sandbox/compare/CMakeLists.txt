# sandbox/compare: `sandbox compare`: designs run on the same bed, metric changes with intervals.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_compare STATIC
  bed_spread.cpp
  bed_spread.h
  compare_command.cpp
  compare_command.h
  compare_design.cpp
  compare_design.h
)
target_link_libraries(rasp_compare PUBLIC rasp_run rasp_stats)

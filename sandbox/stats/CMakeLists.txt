# sandbox/stats: Statistics, model selection (fits, BIC) and sensitivity indices.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_stats STATIC
  model_selection.cpp
  sensitivity.cpp
  statistics.cpp
  model_selection.h
  sensitivity.h
  statistics.h
)
# Boost.Math (header-only, Debian libboost-math-dev): the exact χ² quantile of model_selection.cpp.
target_link_libraries(rasp_stats PUBLIC rasp_core Boost::headers)

# sandbox/sweep: `sandbox sweep`: parameter sweeps over processes and MPI ranks, sensitivity reports.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_sweep STATIC
  sweep_command.cpp
  sweep_file.cpp
  sweep_report.cpp
  sweep_command.h
  sweep_file.h
  sweep_report.h
)
target_link_libraries(rasp_sweep PUBLIC rasp_scene rasp_output rasp_stats MPI::MPI_CXX)

# sandbox/diagnose: `sandbox diagnose`: measured data against the model, candidate causes, verdicts.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_diagnose STATIC
  diagnose_command.cpp
  diagnosis_decision.cpp
  diagnosis_driver.cpp
  diagnosis_kinds.cpp
  diagnosis_report.cpp
  drop_diagnosis.cpp
  drop_simulator.cpp
  flight_simulator.cpp
  flow_diagnosis.cpp
  incline_diagnosis.cpp
  incline_simulator.cpp
  measurement.cpp
  oblique_diagnosis.cpp
  oblique_simulator.cpp
  plausibility.cpp
  diagnose_command.h
  diagnosis_decision.h
  diagnosis_driver.h
  diagnosis_kind.h
  diagnosis_report.h
  drop_diagnosis.h
  drop_simulator.h
  flight_simulator.h
  flow_diagnosis.h
  incline_simulator.h
  measurement.h
  oblique_simulator.h
  plausibility.h
)
target_link_libraries(rasp_diagnose PUBLIC rasp_engine rasp_output rasp_stats)

# contact_models: Stateless contact kernels (geometry in, forces out) and the restitution calibration; core types only.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_contact_models STATIC
  restitution_calibration.cpp
  restitution_law.cpp
  contact_types.h
  epsd2.h
  hertz_mindlin.h
  hertz_mindlin_epsd2.h
  hertz_mindlin_model.h
  restitution_calibration.h
  restitution_law.h
)
target_link_libraries(rasp_contact_models PUBLIC rasp_core)

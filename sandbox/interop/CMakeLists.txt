# sandbox/interop: other codes' formats. `sandbox export liggghts` (a scene as a LIGGGHTS 3.8 deck for MPI
# runs) and `sandbox import liggghts` (that run's outputs as our run folder); docs/scale-out.md.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_interop STATIC
  drop_test_replay.cpp
  liggghts_deck.cpp
  liggghts_dump.cpp
  liggghts_export.cpp
  liggghts_import.cpp
  liggghts_expressible.cpp
  liggghts_readme.cpp
  liggghts_restitution.cpp
  scene_key_location.cpp
  scene_world.cpp
  drop_test_replay.h
  liggghts_commands.h
  liggghts_deck.h
  liggghts_dump.h
  liggghts_expressible.h
  liggghts_readme.h
  liggghts_restitution.h
  scene_key_location.h
  scene_world.h
)
target_link_libraries(rasp_interop PUBLIC rasp_run)

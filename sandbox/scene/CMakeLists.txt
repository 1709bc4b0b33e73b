# sandbox/scene: Scene files: YAML -> validated Scene (SI units).
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_scene STATIC
  scene_parse.cpp
  scene.h
)
target_link_libraries(rasp_scene PUBLIC rasp_core rasp_geometry rasp_camera)

# render/camera: The high-speed camera: its definition in a scene, its validation and the pinhole model.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_camera STATIC
  camera.cpp
  camera_parse.cpp
  camera.h
  camera_parse.h
)
target_link_libraries(rasp_camera PUBLIC rasp_core rasp_image)

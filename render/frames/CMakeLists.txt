# render/frames: Offscreen rendering (OSMesa) of the camera frames, frame states, videos, `sandbox render`.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_frames STATIC
  frame_recorder.cpp
  frame_state.cpp
  occlusion_culling.cpp
  offscreen_renderer.cpp
  render_command.cpp
  frame_recorder.h
  frame_state.h
  occlusion_culling.h
  offscreen_renderer.h
  render_command.h
  shaders.h
)
target_link_libraries(rasp_frames PUBLIC rasp_engine rasp_camera rasp_image PkgConfig::OSMESA)

# sandbox/track: `sandbox track`: particles found and linked in high-speed footage, flow metrics from the tracks.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_track STATIC
  gray_frame.cpp
  track_camera.cpp
  track_command.cpp
  track_detect.cpp
  track_frames.cpp
  track_link.cpp
  track_step.cpp
  track_metrics.cpp
  gray_frame.h
  track_camera.h
  track_command.h
  track_detect.h
  track_frames.h
  track_link.h
  track_step.h
  track_metrics.h
)
target_link_libraries(rasp_track PUBLIC rasp_output rasp_image rasp_stats)

# render/image: Images without OpenGL: RGB/grey buffers, PNG files (libpng), colour maps, the bitmap font, overlays, sensor noise.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_image STATIC
  bitmap_font.cpp
  color_map.cpp
  image.cpp
  overlay.cpp
  sensor_noise.cpp
  bitmap_font.h
  color_map.h
  image.h
  overlay.h
  sensor_noise.h
)
target_link_libraries(rasp_image PUBLIC rasp_core rasp_stats PkgConfig::PNG)

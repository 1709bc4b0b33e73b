# sandbox/geometry: Triangle meshes: import (assimp), generated parts, sphere-triangle geometry and the Bullet triangle queries.
# Layer rules: docs/architecture.md. Sources listed by hand, no globs.
add_library(rasp_geometry STATIC
  bullet_mesh_collider.cpp
  bullet_settings.cpp
  cutter_generator.cpp
  mesh_import.cpp
  part_generator.cpp
  part_library.cpp
  tri_mesh.cpp
  bullet_settings.h
  cutter_generator.h
  mesh_collider.h
  mesh_import.h
  part_generator.h
  part_library.h
  sphere_triangle.h
  tri_mesh.h
)
target_link_libraries(rasp_geometry PUBLIC rasp_core assimp::assimp PkgConfig::BULLET)

# Tests of stages/: one subdirectory per stage library, mirroring the source tree.
add_subdirectory(subdivide)
add_subdirectory(bake)
add_subdirectory(report)
add_subdirectory(render)
add_subdirectory(thumbnails)
add_subdirectory(environment)
add_subdirectory(publish)

add_subdirectory(environment)
add_subdirectory(import)
add_subdirectory(bake)
add_subdirectory(subdivide)

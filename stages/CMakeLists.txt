add_subdirectory(environment)
add_subdirectory(bake)

add_subdirectory(gpu)
add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(engine)

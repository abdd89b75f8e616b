# examples/: the project's own inputs (see README)
# make_showroom writes the showroom's generated inputs (sphere grid, creased cage, glTF model,
# studio HDR); the outputs are committed and tests/examples checks they are still current.
add_executable(make_showroom tools/make_showroom.cpp)

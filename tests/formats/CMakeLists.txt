# Tests of formats/: one subdirectory per format library, mirroring the source tree.
add_subdirectory(image)
add_subdirectory(ktx2)
add_subdirectory(gltf)
add_subdirectory(usd)

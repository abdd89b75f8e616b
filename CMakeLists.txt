cmake_minimum_required(VERSION 3.25)
project(heliograph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HELIOGRAPH_WERROR "Treat warnings as errors (CI)" OFF)
option(HELIOGRAPH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(HELIOGRAPH_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; the fuzz preset)" OFF)
add_compile_options(-Wall -Wextra)
if(HELIOGRAPH_WERROR)
  add_compile_options(-Werror)
endif()
if(HELIOGRAPH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)
include(GNUInstallDirs)
# Modules (libheliograph_*.so) install to LIBDIR/heliograph; the binary looks for them there
# through this path relative to BINDIR (pipeline/core/module_loader.h).
file(RELATIVE_PATH HELIOGRAPH_INSTALLED_MODULE_DIR "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}/heliograph")
include(cmake/Shaders.cmake)

# Where the shared test assets live; tests that need them skip when the folder is absent.
set(HELIOGRAPH_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "shared/ assets folder")

add_subdirectory(shaders)
add_subdirectory(pipeline)
add_subdirectory(formats)
add_subdirectory(stages)
add_subdirectory(pipeline/cli)
add_subdirectory(examples)

enable_testing()
add_subdirectory(tests)

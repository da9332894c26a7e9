cmake_minimum_required(VERSION 3.16)
# VTK's MPI target (pulled in by ParaView's VTK) needs the C language enabled.
project(Texkit VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(TEXKIT_KERNEL_ONLY "Build only the VTK-free kernel library (txk) and its unit tests" OFF)
option(TEXKIT_ENABLE_SANITIZERS "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TEXKIT_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin (needs ParaView's own VTK)" ON)
option(TEXKIT_WRAP_PYTHON "Wrap the VTK modules for Python as the package 'txk'" ON)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")
include(TexkitSanitizers)
include(CTest)
include(TexkitDependencies)

add_subdirectory(Filters/Kernel)

if (NOT TEXKIT_KERNEL_ONLY)
  include(TexkitModules)
  if (BUILD_TESTING)
    # Where tests write their files; set here, as Apps' tests use it too (set in Testing/, it was
    # empty there, and the example tests wrote to /example-built.vtp and /example-installed).
    set(TEXKIT_TEST_TEMP_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
    file(MAKE_DIRECTORY "${TEXKIT_TEST_TEMP_DIR}")
    add_subdirectory(Testing)
  endif ()
  add_subdirectory(Apps)
  include(TexkitPackage)
endif ()

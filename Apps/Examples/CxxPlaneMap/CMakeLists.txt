# Texkit's C++ example. Inside Texkit's build it uses the built modules; on its own it finds an
# installed Texkit:  cmake -S . -B build -DTexkit_DIR=<prefix>/lib/cmake/Texkit
cmake_minimum_required(VERSION 3.16)
if (NOT TARGET Texkit::FiltersTexture)
  project(TexkitPlaneMapExample LANGUAGES C CXX)
  find_package(Texkit REQUIRED)
  find_package(VTK REQUIRED COMPONENTS FiltersSources IOXML)
endif ()

add_executable(txk-example-plane-map PlaneMapExample.cxx)
target_link_libraries(txk-example-plane-map PRIVATE
  Texkit::FiltersTexture Texkit::IOImage VTK::FiltersSources VTK::IOXML VTK::CommonDataModel)

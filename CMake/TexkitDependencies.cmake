# Finds Texkit's dependencies. A missing one stops the configure with the Debian package that provides it.
# The list of packages is Utilities/debian-packages.txt; Utilities/setup.sh installs them.

macro (texkit_require_package name debian_package)
  find_package(${name} ${ARGN})
  if (NOT ${name}_FOUND)
    message(FATAL_ERROR
      "Texkit needs ${name}, which was not found. On Debian 12 install the package '${debian_package}' "
      "(or run Utilities/setup.sh, which installs everything in Utilities/debian-packages.txt).")
  endif ()
endmacro ()

texkit_require_package(glm libglm-dev CONFIG)
if (NOT TARGET glm::glm)
  add_library(glm::glm INTERFACE IMPORTED)
  set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GLM_INCLUDE_DIRS}")
endif ()
# Sparse solvers of the atlas kernel (linked privately: users of the kernel headers need only GLM).
texkit_require_package(Eigen3 libeigen3-dev CONFIG)

if (BUILD_TESTING)
  texkit_require_package(GTest libgtest-dev)
  include(GoogleTest)
endif ()

if (TEXKIT_KERNEL_ONLY)
  return ()
endif ()

# ---- VTK: ParaView's by default, any VTK >= 9.1 through VTK_DIR ----
set(TEXKIT_PARAVIEW_VTK_DIR "/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk")
set(TEXKIT_HAVE_PARAVIEW OFF)
if (TEXKIT_BUILD_PARAVIEW_PLUGIN AND (NOT VTK_DIR OR VTK_DIR MATCHES "paraview"))
  # RemotingCore only: a bare find_package(ParaView) asks for the Qt client components too.
  find_package(ParaView QUIET COMPONENTS RemotingCore)
  if (ParaView_FOUND)
    set(TEXKIT_HAVE_PARAVIEW ON)
  else ()
    message(STATUS "Texkit: ParaView (Debian packages 'paraview-dev', 'python3-paraview') not found; "
      "the ParaView plugin is not built.")
  endif ()
elseif (TEXKIT_BUILD_PARAVIEW_PLUGIN)
  message(STATUS "Texkit: VTK_DIR=${VTK_DIR} is not ParaView's VTK; the ParaView plugin is not built.")
endif ()
if (NOT VTK_DIR AND EXISTS "${TEXKIT_PARAVIEW_VTK_DIR}")
  set(VTK_DIR "${TEXKIT_PARAVIEW_VTK_DIR}" CACHE PATH "VTK's CMake package directory")
endif ()
if (VTK_DIR STREQUAL TEXKIT_PARAVIEW_VTK_DIR)
  # ParaView's VTK links GLEW and MPI through their development packages; without them its CMake
  # package fails with messages that do not say which package is missing.
  texkit_require_package(GLEW libglew-dev)
  texkit_require_package(MPI libopenmpi-dev COMPONENTS C)
endif ()

set(TEXKIT_VTK_COMPONENTS
  CommonComputationalGeometry CommonCore CommonDataModel CommonExecutionModel CommonMath CommonMisc
  CommonSystem CommonTransforms
  FiltersCore FiltersExtraction FiltersGeneral FiltersGeometry FiltersHybrid FiltersModeling
  FiltersParallel FiltersSources
  IOCore IOGeometry IOImage IOLegacy IOPLY IOXML
  ImagingCore ImagingGeneral ImagingHybrid ImagingSources
  ParallelCore
  InteractionStyle RenderingCore RenderingOpenGL2 RenderingFreeType RenderingVolume RenderingVolumeOpenGL2
  TestingRendering)
find_package(VTK 9.1 QUIET COMPONENTS ${TEXKIT_VTK_COMPONENTS})
if (NOT VTK_FOUND)
  message(FATAL_ERROR
    "Texkit needs VTK >= 9.1 with the components ${TEXKIT_VTK_COMPONENTS}. "
    "By default it uses ParaView 5.11's VTK (Debian packages 'paraview', 'paraview-dev', 'python3-paraview'); "
    "point VTK_DIR at another VTK's lib/cmake/vtk-9.x to use that one. VTK said: ${VTK_NOT_FOUND_MESSAGE}")
endif ()
message(STATUS "Texkit: VTK ${VTK_VERSION} from ${VTK_DIR}")

if (TEXKIT_WRAP_PYTHON AND NOT VTK_WRAP_PYTHON)
  message(STATUS "Texkit: this VTK was built without Python wrapping; the 'txk' Python package is not built.")
  set(TEXKIT_WRAP_PYTHON OFF)
endif ()
if (TEXKIT_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
endif ()

# ---- OpenImageIO (reader, and the benchmark's anchor) ----
texkit_require_package(OpenImageIO libopenimageio-dev CONFIG)
# Debian's OpenImageIO target lists /usr/include/opencv4, which is not installed: CMake refuses a missing
# include path of an imported target, so drop it.
foreach (_texkit_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_texkit_dirs OpenImageIO::OpenImageIO ${_texkit_prop})
  if (_texkit_dirs)
    list(FILTER _texkit_dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_texkit_prop} "${_texkit_dirs}")
  endif ()
endforeach ()

# ---- OpenVDB (volume textures) ----
list(APPEND CMAKE_MODULE_PATH "/usr/lib/x86_64-linux-gnu/cmake/OpenVDB")
find_package(OpenVDB QUIET)
if (NOT OpenVDB_FOUND)
  message(FATAL_ERROR
    "Texkit needs OpenVDB, which was not found. On Debian 12 install 'libopenvdb-dev', "
    "'libboost-iostreams-dev' and 'python3-imath' (Imath's CMake config needs the last one), "
    "or run Utilities/setup.sh.")
endif ()

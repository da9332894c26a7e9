# Texkit's tests. Labels: unit (GoogleTest), image (regression images), python (pvpython), bench-smoke.

# Tests that render need an X server (Debian's VTK has no EGL/OSMesa): run ctest under xvfb-run, as
# Utilities/texkit does. Everything else runs without one.

add_subdirectory(Cxx)
add_subdirectory(Rendering)
add_subdirectory(Benchmarks)
if (TEXKIT_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()

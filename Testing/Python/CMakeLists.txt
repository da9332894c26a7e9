# Python tests, run by pvpython (ParaView's interpreter) with the build tree's 'txk' package on the path.
find_program(TEXKIT_PVPYTHON NAMES pvpython DOC "ParaView's Python interpreter")
if (TEXKIT_PVPYTHON)
  set(_texkit_python "${TEXKIT_PVPYTHON}")
else ()
  set(_texkit_python "${Python3_EXECUTABLE}")
endif ()
set(_texkit_python_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${TEXKIT_PYTHON_DESTINATION}"
  "TEXKIT_DATA_DIR=${CMAKE_SOURCE_DIR}/Data"
  "TEXKIT_TEST_TEMP_DIR=${TEXKIT_TEST_TEMP_DIR}")

add_test(NAME python.txk-pipeline
  COMMAND "${_texkit_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkPipeline.py")
set_tests_properties(python.txk-pipeline PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")

if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-plugin
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkPlugin.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-plugin PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
  add_test(NAME python.paraview-plugin-mappings
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkPluginMappings.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-plugin-mappings PROPERTIES LABELS python
    ENVIRONMENT "${_texkit_python_env}")
endif ()

# The README's pvpython example, run as written (it renders, so it needs the X server ctest runs under).
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.readme-example
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_SOURCE_DIR}/Apps/Examples/Python/plane_map.py"
      "$<TARGET_FILE:Texkit>" "${TEXKIT_TEST_TEMP_DIR}/readme-example.png"
      --baseline "${CMAKE_SOURCE_DIR}/Data/Baseline/example-plane-map.png")
  set_tests_properties(python.readme-example PROPERTIES LABELS python RESOURCE_LOCK texkit-x-display
    PASS_REGULAR_EXPRESSION "u in \\[0.000, 1.000\\].*matches the baseline")
endif ()

# Issue 8: the plugin's proxies, bad use from Python, serial vs distributed runs, streamed reads,
# and the apply-texture example against its baseline.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-plugin-proxies
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkPluginProxies.py" "$<TARGET_FILE:Texkit>"
      "${CMAKE_SOURCE_DIR}/Apps/ParaViewPlugin")
  set_tests_properties(python.paraview-plugin-proxies PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
  add_test(NAME python.bad-use
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkBadUse.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.bad-use PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
  find_program(TEXKIT_PVBATCH NAMES pvbatch DOC "ParaView's batch interpreter (MPI)")
  find_program(TEXKIT_MPIRUN NAMES mpirun DOC "MPI launcher (Debian package openmpi-bin)")
  if (TEXKIT_PVBATCH AND TEXKIT_MPIRUN)
    add_test(NAME python.distributed
      COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkDistributed.py" "$<TARGET_FILE:Texkit>"
        --pvbatch "${TEXKIT_PVBATCH}" --mpirun "${TEXKIT_MPIRUN}" --np 2
        --out "${TEXKIT_TEST_TEMP_DIR}/distributed")
    set_tests_properties(python.distributed PROPERTIES LABELS python RESOURCE_LOCK texkit-x-display
      TIMEOUT 900 ENVIRONMENT "${_texkit_python_env}")
  endif ()
  add_test(NAME python.example-apply-texture-methods
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_SOURCE_DIR}/Apps/Examples/Python/apply_texture_methods.py"
      "$<TARGET_FILE:Texkit>" "${TEXKIT_TEST_TEMP_DIR}/apply-texture-methods.png"
      --baseline "${CMAKE_SOURCE_DIR}/Data/Baseline/example-apply-texture-methods.png")
  set_tests_properties(python.example-apply-texture-methods PROPERTIES LABELS python
    RESOURCE_LOCK texkit-x-display)
  # Issue 8: the texture-filtering and carving examples, each against its baseline.
  foreach (_texkit_example IN ITEMS texture-filter-methods carve-volume)
    string(REPLACE "-" "_" _texkit_example_script "${_texkit_example}")
    add_test(NAME python.example-${_texkit_example}
      COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_SOURCE_DIR}/Apps/Examples/Python/${_texkit_example_script}.py"
        "$<TARGET_FILE:Texkit>" "${TEXKIT_TEST_TEMP_DIR}/${_texkit_example}.png"
        --baseline "${CMAKE_SOURCE_DIR}/Data/Baseline/example-${_texkit_example}.png")
    set_tests_properties(python.example-${_texkit_example} PROPERTIES LABELS python
      RESOURCE_LOCK texkit-x-display PASS_REGULAR_EXPRESSION "matches the baseline")
  endforeach ()
endif ()
add_test(NAME python.streaming
  COMMAND "${_texkit_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkStreaming.py")
set_tests_properties(python.streaming PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")

# OpenVDB writer and reader proxies: a grid written and read back, dense and sparse, and rendered.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-openvdb
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkOpenVDBPlugin.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-openvdb PROPERTIES LABELS python RESOURCE_LOCK texkit-x-display
    ENVIRONMENT "${_texkit_python_env}")
endif ()

# Volume textures: the TxkProbeVolumeTexture proxy against Resample With Dataset, mip report, wrap.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-volume-probe
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkVolumePlugin.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-volume-probe PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
endif ()

# Procedural solid textures: texture proxies, source and apply filter against the VTK classes.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-procedural
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkProceduralPlugin.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-procedural PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
endif ()

# Issue 6: a 3D image as a solid texture (ImageSolidTexture proxy) against the VTK classes.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-image-texture
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkImageTexturePlugin.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-image-texture PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
endif ()

# Issue 7: the texture-atlas proxy.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-atlas
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkAtlasPlugin.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-atlas PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
endif ()

# Issue 4: TxkApplyTexture's PyramidFileName with .tx files made by maketx, against the built pyramid.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-pyramid-file
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkPyramidFilePlugin.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-pyramid-file PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
endif ()

# Issue 6, carving: the phantom, carve-volume and carve-surface proxies against the VTK classes.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  add_test(NAME python.paraview-carving
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkCarvingPlugin.py" "$<TARGET_FILE:Texkit>")
  set_tests_properties(python.paraview-carving PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
endif ()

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

# A pvpython test of the plugin: python.<name> runs <script> with the plugin's path and any ARGS;
# X_DISPLAY for tests that render (one process at a time on the X server).
function(texkit_add_plugin_test name script)
  cmake_parse_arguments(PARSE_ARGV 2 _test "X_DISPLAY" "" "ARGS")
  add_test(NAME python.${name}
    COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/${script}" "$<TARGET_FILE:Texkit>" ${_test_ARGS})
  set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")
  if (_test_X_DISPLAY)
    set_tests_properties(python.${name} PROPERTIES RESOURCE_LOCK texkit-x-display)
  endif ()
endfunction()

add_test(NAME python.txk-pipeline
  COMMAND "${_texkit_python}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkPipeline.py")
set_tests_properties(python.txk-pipeline PROPERTIES LABELS python ENVIRONMENT "${_texkit_python_env}")

if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  texkit_add_plugin_test(paraview-plugin TestTxkPlugin.py)
  texkit_add_plugin_test(paraview-plugin-mappings TestTxkPluginMappings.py)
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
  texkit_add_plugin_test(paraview-plugin-proxies TestTxkPluginProxies.py ARGS "${CMAKE_SOURCE_DIR}/Apps/ParaViewPlugin")
  texkit_add_plugin_test(bad-use TestTxkBadUse.py)
  texkit_add_plugin_test(paraview-plugin-surface-detail TestTxkPluginSurfaceDetail.py)
  find_program(TEXKIT_PVBATCH NAMES pvbatch DOC "ParaView's batch interpreter (MPI)")
  find_program(TEXKIT_MPIRUN NAMES mpirun DOC "MPI launcher (Debian package openmpi-bin)")
  if (TEXKIT_PVBATCH AND TEXKIT_MPIRUN)
    add_test(NAME python.distributed
      COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkDistributed.py" "$<TARGET_FILE:Texkit>"
        --pvbatch "${TEXKIT_PVBATCH}" --mpirun "${TEXKIT_MPIRUN}" --np 2
        --out "${TEXKIT_TEST_TEMP_DIR}/distributed")
    set_tests_properties(python.distributed PROPERTIES LABELS python RESOURCE_LOCK texkit-x-display
      TIMEOUT 900 ENVIRONMENT "${_texkit_python_env}")
    # Bump and displacement maps: serial and 2 ranks agree exactly with the ghost level they ask for.
    add_test(NAME python.surface-detail-distributed
      COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkSurfaceDetailDistributed.py"
        "$<TARGET_FILE:Texkit>" --pvbatch "${TEXKIT_PVBATCH}" --mpirun "${TEXKIT_MPIRUN}" --np 2
        --out "${TEXKIT_TEST_TEMP_DIR}")
    set_tests_properties(python.surface-detail-distributed PROPERTIES LABELS python
      RESOURCE_LOCK texkit-x-display TIMEOUT 600 ENVIRONMENT "${_texkit_python_env}")
    # Solid-texture edge-length footprints and carved-surface normals: serial and 2 ranks agree
    # exactly with the ghost level / voxel layer the filters ask for.
    add_test(NAME python.solid-carving-distributed
      COMMAND "${TEXKIT_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTxkSolidCarvingDistributed.py"
        "$<TARGET_FILE:Texkit>" --pvbatch "${TEXKIT_PVBATCH}" --mpirun "${TEXKIT_MPIRUN}" --np 2
        --out "${TEXKIT_TEST_TEMP_DIR}")
    set_tests_properties(python.solid-carving-distributed PROPERTIES LABELS python
      RESOURCE_LOCK texkit-x-display TIMEOUT 600 ENVIRONMENT "${_texkit_python_env}")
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

# The proxies of each topic against the VTK classes run with the same parameters.
if (TEXKIT_HAVE_PARAVIEW AND TEXKIT_PVPYTHON)
  # OpenVDB writer and reader: a grid written and read back, dense and sparse, and rendered.
  texkit_add_plugin_test(paraview-openvdb TestTxkOpenVDBPlugin.py X_DISPLAY)
  # Volume textures: TxkProbeVolumeTexture against Resample With Dataset, mip report, wrap.
  texkit_add_plugin_test(paraview-volume-probe TestTxkVolumePlugin.py)
  # Procedural solid textures: texture proxies, source and apply filter.
  texkit_add_plugin_test(paraview-procedural TestTxkProceduralPlugin.py)
  # Issue 6: a 3D image as a solid texture (ImageSolidTexture proxy).
  texkit_add_plugin_test(paraview-image-texture TestTxkImageTexturePlugin.py)
  # Issue 7: the texture-atlas proxy.
  texkit_add_plugin_test(paraview-atlas TestTxkAtlasPlugin.py)
  # Issue 4: TxkApplyTexture's PyramidFileName with .tx files made by maketx, against the built pyramid.
  texkit_add_plugin_test(paraview-pyramid-file TestTxkPyramidFilePlugin.py)
  # Issue 6, carving: the phantom, carve-volume and carve-surface proxies.
  texkit_add_plugin_test(paraview-carving TestTxkCarvingPlugin.py)
endif ()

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
      "$<TARGET_FILE:Texkit>" "${TEXKIT_TEST_TEMP_DIR}/readme-example.png")
  set_tests_properties(python.readme-example PROPERTIES LABELS python RESOURCE_LOCK texkit-x-display
    PASS_REGULAR_EXPRESSION "u in \\[0.000, 1.000\\]")
endif ()

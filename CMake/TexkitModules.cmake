# Scans and builds Texkit's VTK modules, wraps them for Python as the package 'txk',
# and builds the ParaView plugin around them.

# Every folder Filters/<Name> and IO/<Name> with a vtk.module file is one module, built by default.
file(GLOB TEXKIT_MODULE_FILES CONFIGURE_DEPENDS
  "${CMAKE_SOURCE_DIR}/Filters/*/vtk.module"
  "${CMAKE_SOURCE_DIR}/IO/*/vtk.module")

vtk_module_scan(
  MODULE_FILES      ${TEXKIT_MODULE_FILES}
  WANT_BY_DEFAULT   ON
  PROVIDES_MODULES  TEXKIT_MODULES
  ENABLE_TESTS      OFF)

vtk_module_build(
  MODULES             ${TEXKIT_MODULES}
  PACKAGE             Texkit
  INSTALL_EXPORT      TexkitTargets
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/texkit"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/Texkit"
  VERSION             "${PROJECT_VERSION}"
  SOVERSION           "${PROJECT_VERSION_MAJOR}"
  TEST_DIRECTORY_NAME NONE)

if (TEXKIT_WRAP_PYTHON)
  vtk_module_python_default_destination(TEXKIT_PYTHON_DESTINATION)
  vtk_module_wrap_python(
    MODULES             ${TEXKIT_MODULES}
    TARGET              Texkit::Python
    WRAPPED_MODULES     TEXKIT_PYTHON_MODULES
    PYTHON_PACKAGE      "txk"
    MODULE_DESTINATION  "${TEXKIT_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    INSTALL_EXPORT      TexkitPython
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/Texkit"
    BUILD_STATIC        OFF
    INSTALL_HEADERS     OFF)
  set(TEXKIT_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/${TEXKIT_PYTHON_DESTINATION}/txk")
  configure_file("${CMAKE_SOURCE_DIR}/Wrapping/Python/txk/__init__.py"
    "${TEXKIT_PYTHON_PACKAGE_DIR}/__init__.py" COPYONLY)
  install(FILES "${TEXKIT_PYTHON_PACKAGE_DIR}/__init__.py"
    DESTINATION "${TEXKIT_PYTHON_DESTINATION}/txk")
endif ()

if (TEXKIT_HAVE_PARAVIEW)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_SOURCE_DIR}/Apps/ParaViewPlugin/paraview.plugin"
    PROVIDES_PLUGINS  TEXKIT_PLUGINS
    ENABLE_BY_DEFAULT ON
    HIDE_PLUGINS_FROM_CACHE ON)
  # Debian's ParaView is built with Qt, so by default the plugin's XML would be turned into Qt help,
  # which needs Qt's development files.
  paraview_plugin_build(
    PLUGINS           ${TEXKIT_PLUGINS}
    TARGET            TexkitPlugins
    PLUGINS_FILE_NAME "texkit.plugins.xml"
    INSTALL_HEADERS   OFF
    INSTALL_EXPORT    TexkitPluginTargets
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Texkit"
    DISABLE_XML_DOCUMENTATION ON)
  set(TEXKIT_PLUGIN_FILE "$<TARGET_FILE:Texkit>")
endif ()

# One Server Manager XML file per Texkit module (Texkit<Module>.xml); every new filter, source or reader
# adds its proxy there. The plugin carries every Texkit module.
file(GLOB TEXKIT_PLUGIN_XML CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/Texkit*.xml")
paraview_add_plugin(Texkit
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES ${TEXKIT_MODULES}
  SERVER_MANAGER_XML ${TEXKIT_PLUGIN_XML})

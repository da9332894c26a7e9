# One Server Manager XML file per Texkit module; every new filter, source or reader adds its proxy there.
paraview_add_plugin(Texkit
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES Texkit::FiltersTexture Texkit::IOImage
  SERVER_MANAGER_XML
    TexkitFilters.xml
    TexkitReaders.xml)

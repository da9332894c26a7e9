vtk_module_add_module(Texkit::FiltersTexture
  CLASSES
    vtkTxkTextureMapToPlane
  PRIVATE_HEADERS
    vtkTxkArrayChecks.h
  SOURCES
    vtkTxkArrayChecks.cxx)
vtk_module_link(Texkit::FiltersTexture PRIVATE Texkit::Kernel)

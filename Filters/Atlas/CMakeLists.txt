vtk_module_add_module(Texkit::FiltersAtlas
  CLASSES
    vtkTxkTextureAtlas
  PRIVATE_HEADERS
    vtkTxkSurfaceTriangles.h
  SOURCES
    vtkTxkSurfaceTriangles.cxx)
# The kernel does the work; the point duplication helpers of Texkit::FiltersTexture copy arrays.
vtk_module_link(Texkit::FiltersAtlas PRIVATE Texkit::Kernel)

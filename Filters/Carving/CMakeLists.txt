vtk_module_add_module(Texkit::FiltersCarving
  CLASSES
    vtkTxkSheppLoganSource
    vtkTxkCarveVolume
    vtkTxkCarveSurface
  PRIVATE_HEADERS
    vtkTxkCarvingHelpers.h
  SOURCES
    vtkTxkCarvingHelpers.cxx)
vtk_module_link(Texkit::FiltersCarving PRIVATE Texkit::Kernel)

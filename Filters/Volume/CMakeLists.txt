vtk_module_add_module(Texkit::FiltersVolume
  CLASSES
    vtkTxkProbeVolumeTexture
    vtkTxkImageSolidTexture
  PRIVATE_HEADERS
    vtkTxkVolumeConversion.h
  SOURCES
    vtkTxkVolumeConversion.cxx)
vtk_module_link(Texkit::FiltersVolume PRIVATE Texkit::Kernel)

vtk_module_add_module(Texkit::IOImage
  CLASSES
    vtkTxkImageReader)
# OpenImageIO stays private: no OIIO type appears in a wrapped header.
vtk_module_link(Texkit::IOImage PRIVATE OpenImageIO::OpenImageIO)

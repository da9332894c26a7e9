vtk_module_add_module(Texkit::FiltersProcedural
  CLASSES
    vtkTxkSolidTexture
    vtkTxkNoiseTexture
    vtkTxkProceduralTexture
    vtkTxkHypertexture
    vtkTxkSolidTextureSource
    vtkTxkApplySolidTexture
  PRIVATE_HEADERS
    vtkTxkColorPoints.h)
vtk_module_link(Texkit::FiltersProcedural PRIVATE Texkit::Kernel)

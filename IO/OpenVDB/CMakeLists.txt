vtk_module_add_module(Texkit::IOOpenVDB
  CLASSES
    vtkTxkOpenVDBReader
    vtkTxkOpenVDBWriter
  PRIVATE_HEADERS
    vtkTxkOpenVDBCommon.h
    vtkTxkOpenVDBLayout.h
  SOURCES
    vtkTxkOpenVDBCommon.cxx
    vtkTxkOpenVDBLayout.cxx)
# OpenVDB stays private: no OpenVDB type appears in a wrapped header.
vtk_module_link(Texkit::IOOpenVDB PRIVATE OpenVDB::openvdb)

vtk_module_add_module(Texkit::IOOpenVDB
  CLASSES
    vtkTxkOpenVDBReader
    vtkTxkOpenVDBWriter
  PRIVATE_HEADERS
    vtkTxkOpenVDBCommon.h
  SOURCES
    vtkTxkOpenVDBCommon.cxx)
# OpenVDB stays private: no OpenVDB type appears in a wrapped header.
vtk_module_link(Texkit::IOOpenVDB PRIVATE OpenVDB::openvdb)

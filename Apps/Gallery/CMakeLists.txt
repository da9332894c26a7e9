# The demo gallery: scenes shared by the txk-gallery program and the regression-image tests.
add_library(TexkitGalleryScenes STATIC TxkGalleryScenes.cxx)
target_include_directories(TexkitGalleryScenes PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(TexkitGalleryScenes
  PUBLIC
    VTK::RenderingCore
  PRIVATE
    Texkit::FiltersTexture Texkit::IOImage
    VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources VTK::IOPLY VTK::IOGeometry)
target_compile_definitions(TexkitGalleryScenes PRIVATE
  TEXKIT_ASSIMP_MODELS="/usr/share/assimp/models")

add_executable(txk-gallery txk-gallery.cxx)
target_link_libraries(txk-gallery PRIVATE
  TexkitGalleryScenes
  VTK::CommonCore VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)
vtk_module_autoinit(TARGETS txk-gallery MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)
install(TARGETS txk-gallery RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
target_compile_definitions(txk-gallery PRIVATE TEXKIT_DATA_DIR="${CMAKE_SOURCE_DIR}/Data")

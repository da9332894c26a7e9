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

# Issue 7: texture atlases (TxkGalleryAtlasScenes.cxx).
target_sources(TexkitGalleryScenes PRIVATE TxkGalleryAtlasScenes.cxx)
target_link_libraries(TexkitGalleryScenes PRIVATE Texkit::FiltersAtlas VTK::FiltersCore VTK::IOPLY)

# Issue 6, procedural textures: wood and marble surfaces, band-limited plane, cloud and fire volumes
# (TxkGalleryProceduralScenes.cxx).
target_sources(TexkitGalleryScenes PRIVATE TxkGalleryProceduralScenes.cxx)
target_link_libraries(TexkitGalleryScenes PRIVATE Texkit::FiltersProcedural
  VTK::FiltersModeling VTK::FiltersSources VTK::IOPLY VTK::RenderingVolume VTK::RenderingVolumeOpenGL2)

# Issue 6, carving: the head and the phantom carved out of wood and marble
# (TxkGalleryCarvingScenes.cxx, built from txk-carve's scene pieces in Apps/Carve).
target_sources(TexkitGalleryScenes PRIVATE TxkGalleryCarvingScenes.cxx)
target_link_libraries(TexkitGalleryScenes PRIVATE TexkitCarveScene Texkit::FiltersCarving
  Texkit::FiltersProcedural VTK::CommonDataModel)

# Issue 5, volume textures: a head MRI's skin coloured from a 3D checker tile through
# vtkTxkProbeVolumeTexture, plain and mip-mapped (TxkGalleryVolumeScenes.cxx).
target_sources(TexkitGalleryScenes PRIVATE TxkGalleryVolumeScenes.cxx)
target_link_libraries(TexkitGalleryScenes PRIVATE Texkit::FiltersVolume
  VTK::FiltersCore VTK::ImagingCore VTK::IOImage)

# Issue 5, OpenVDB: a level-set torus written to .vdb and read back, dense and sparse
# (TxkGalleryOpenVDBScenes.cxx).
target_sources(TexkitGalleryScenes PRIVATE TxkGalleryOpenVDBScenes.cxx)
target_link_libraries(TexkitGalleryScenes PRIVATE Texkit::IOOpenVDB
  VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources)

# Bump, normal and displacement maps: a brick height field on a sphere, bumped and displaced
# (TxkGalleryDetailScenes.cxx).
target_sources(TexkitGalleryScenes PRIVATE TxkGalleryDetailScenes.cxx)
target_link_libraries(TexkitGalleryScenes PRIVATE Texkit::FiltersTexture
  VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources)

if (BUILD_TESTING)
  add_test(NAME app.TxkGallery.UnwritableOutputFailsWithStatus1
    COMMAND "${CMAKE_COMMAND}" -DGALLERY=$<TARGET_FILE:txk-gallery>
      -DOUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary/gallery-output-is-a-file
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGalleryUnwritableOutput.cmake")
  set_tests_properties(app.TxkGallery.UnwritableOutputFailsWithStatus1 PROPERTIES LABELS "unit")
  add_test(NAME app.TxkGallery.CommandLine
    COMMAND "${CMAKE_COMMAND}" -DGALLERY=$<TARGET_FILE:txk-gallery>
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGalleryCommandLine.cmake")
  set_tests_properties(app.TxkGallery.CommandLine PROPERTIES LABELS "unit")
endif ()

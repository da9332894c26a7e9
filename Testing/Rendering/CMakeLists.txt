# Regression images: every gallery scene rendered offscreen and compared with its baseline in Data/Baseline.
# A failing test leaves <scene>.png (what it rendered) and <scene>.diff.png in Testing/Temporary.
add_executable(TestGalleryScene TestGalleryScene.cxx)
target_link_libraries(TestGalleryScene PRIVATE
  TexkitGalleryScenes VTK::CommonCore VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2 VTK::TestingRendering
  VTK::InteractionStyle VTK::RenderingFreeType)
vtk_module_autoinit(TARGETS TestGalleryScene MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType)

set(TEXKIT_IMAGE_SCENES plane-map-wuson-grid plane-map-wuson-wood)
# 2D image textures through vtkTxkTextureRenderer (software rendered, the same on any machine).
list(APPEND TEXKIT_IMAGE_SCENES
  texture-checker-point texture-checker-bilinear texture-checker-mip1 texture-checker-mip2
  texture-checker-mip3 texture-checker-mip4 texture-checker-anisotropic texture-checker-ewa
  texture-wuson-photo)
# Each wrap mode on uv [-1, 2]^2 and each application mode on a lit surface, Texkit's filtering.
list(APPEND TEXKIT_IMAGE_SCENES
  texture-wrap-clamp texture-wrap-repeat texture-wrap-mirror texture-wrap-border
  texture-apply-decal texture-apply-modulate texture-apply-blend texture-apply-add)
# Cylinder and sphere maps seen across the seam and from above a pole.
list(APPEND TEXKIT_IMAGE_SCENES
  sphere-map-seam sphere-map-pole cylinder-map-seam cylinder-map-top)
# Two-stage maps of the Wuson, one per projection.
list(APPEND TEXKIT_IMAGE_SCENES
  two-stage-wuson-object-normal two-stage-wuson-intermediate-normal two-stage-wuson-centroid-ray
  two-stage-wuson-reflected-ray two-stage-wuson-box)
# Issue 7: a checkerboard on the Wuson's atlas, the packed atlas with chart outlines, L2 stretch.
list(APPEND TEXKIT_IMAGE_SCENES
  atlas-wuson-checker atlas-wuson-layout atlas-wuson-stretch)
# Issue 6, carving: the head MRI in wood (cut away) and marble, the phantom, the carved surface.
list(APPEND TEXKIT_IMAGE_SCENES
  carve-head-wood-cutaway carve-head-marble carve-phantom-cutaway carve-head-wood-surface)
# Issue 5, OpenVDB: a level-set torus written to .vdb and read back (contour and sparse bricks).
list(APPEND TEXKIT_IMAGE_SCENES openvdb-torus)
# Issue 5, volume textures: a head MRI's skin coloured from a 3D checker tile, nearest and trilinear
# (aliased) and through the 3D mip pyramid at three footprints.
list(APPEND TEXKIT_IMAGE_SCENES
  volume-head-nearest volume-head-trilinear volume-head-mip-fine volume-head-mip-vertex
  volume-head-mip-coarse)
# Issue 6, procedural textures: wood and marble solid textures on the Wuson and a sphere, a
# minified marble plane point-sampled vs band-limited, hypertexture cloud and fire volumes.
list(APPEND TEXKIT_IMAGE_SCENES
  procedural-wuson-wood procedural-wuson-marble procedural-sphere-marble
  procedural-marble-plane-point procedural-marble-plane-bandlimited
  procedural-hypertexture-cloud procedural-hypertexture-fire)
# Bump and displacement maps: a brick height field on a lit sphere, bumped and displaced.
list(APPEND TEXKIT_IMAGE_SCENES
  detail-sphere-bump-bricks detail-sphere-displaced-bricks)
# Environment maps: an unlit chrome sphere mirroring a procedural lat-long sky, sun and ground.
list(APPEND TEXKIT_IMAGE_SCENES detail-sphere-chrome-environment)
foreach (scene IN LISTS TEXKIT_IMAGE_SCENES)
  # Texkit's software-filtered pictures are deterministic: compare them pixel for pixel too. So are
  # the surface-detail scenes on Mesa's llvmpipe, and VTK's tolerant metric cannot tell their
  # bumped sphere from the displaced one (it passes either against the other's baseline).
  set(exact)
  if (scene MATCHES "^texture-" OR scene MATCHES "^procedural-marble-plane-" OR scene MATCHES "^detail-")
    set(exact --exact 2)
  endif ()
  add_test(NAME "image.${scene}"
    COMMAND TestGalleryScene "${scene}" ${exact}
      -D "${CMAKE_SOURCE_DIR}/Data"
      -V "${CMAKE_SOURCE_DIR}/Data/Baseline/${scene}.png"
      -T "${TEXKIT_TEST_TEMP_DIR}")
  # One process at a time on the X server: ParaView's pvpython aborts with "bad X server
  # connection" when it opens its window while another test renders (seen under Xvfb).
  set_tests_properties("image.${scene}" PROPERTIES LABELS image RESOURCE_LOCK texkit-x-display)
endforeach ()

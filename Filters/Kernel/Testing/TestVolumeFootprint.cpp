#include "txk/VolumeFootprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{

TEST(VolumeFootprint, LevelCount)
{
  EXPECT_EQ(txk::VolumeMipLevelCount({ 1, 1, 1 }), 1);
  EXPECT_EQ(txk::VolumeMipLevelCount({ 2, 1, 1 }), 2);
  EXPECT_EQ(txk::VolumeMipLevelCount({ 256, 256, 256 }), 9);
  EXPECT_EQ(txk::VolumeMipLevelCount({ 5, 3, 9 }), 4);
}

TEST(VolumeFootprint, WidthIsTheLongestJacobianColumnInVoxels)
{
  txk::VolumeGeometry g;
  g.Spacing = glm::dvec3(2.0, 0.5, 1.0);
  const txk::VolumeTransform t(g);
  // columns: 4 world units along x = 2 voxels; 1 along y = 2 voxels; 3 along z = 3 voxels
  glm::dmat3 j(0.0);
  j[0] = glm::dvec3(4, 0, 0);
  j[1] = glm::dvec3(0, 1, 0);
  j[2] = glm::dvec3(0, 0, 3);
  EXPECT_DOUBLE_EQ(txk::VolumeFootprintWidth(t, j), 3.0);
  j[1] = glm::dvec3(0, 2.5, 0); // 5 voxels
  EXPECT_DOUBLE_EQ(txk::VolumeFootprintWidth(t, j), 5.0);
  // isotropic spacing s: the finest axis decides (s / min spacing)
  EXPECT_DOUBLE_EQ(txk::VolumeFootprintWidth(t, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(txk::VolumeFootprintWidth(t, -1.0), 2.0);
}

TEST(VolumeFootprint, RotatedVolumeMeasuresInItsOwnAxes)
{
  txk::VolumeGeometry g;
  g.Spacing = glm::dvec3(1.0, 4.0, 1.0);
  // i axis along world y, j axis along world -x
  g.Direction = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
  const txk::VolumeTransform t(g);
  glm::dmat3 j(0.0);
  j[0] = glm::dvec3(8, 0, 0); // world x = the j axis: 8 / 4 = 2 voxels
  EXPECT_DOUBLE_EQ(txk::VolumeFootprintWidth(t, j), 2.0);
  j[0] = glm::dvec3(0, 8, 0); // world y = the i axis: 8 voxels
  EXPECT_DOUBLE_EQ(txk::VolumeFootprintWidth(t, j), 8.0);
}

TEST(VolumeFootprint, NaNCountsAsZeroInfinityAsCoarsest)
{
  const txk::VolumeTransform t{ txk::VolumeGeometry{} };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  glm::dmat3 j(0.0);
  j[0] = glm::dvec3(nan, 2, 0);
  EXPECT_DOUBLE_EQ(txk::VolumeFootprintWidth(t, j), 2.0);
  j[1] = glm::dvec3(0, -inf, 0);
  EXPECT_EQ(txk::VolumeFootprintWidth(t, j), inf);
  EXPECT_EQ(txk::VolumeFootprintWidth(t, nan), 0.0);
  EXPECT_EQ(txk::VolumeFootprintWidth(t, inf), inf);

  EXPECT_EQ(txk::VolumeLevelOfDetail(0.0, 9, 0.0), 0.0);
  EXPECT_EQ(txk::VolumeLevelOfDetail(nan, 9, 0.0), 0.0);
  EXPECT_EQ(txk::VolumeLevelOfDetail(inf, 9, 0.0), 8.0);
  EXPECT_EQ(txk::VolumeLevelOfDetail(inf, 9, -inf), 0.0);
  EXPECT_EQ(txk::VolumeLevelOfDetail(4.0, 9, nan), 2.0);
  EXPECT_EQ(txk::VolumeLevelOfDetail(1e300, 1, 0.0), 0.0);
  // an invalid transform gives no footprint rather than NaN
  txk::VolumeGeometry bad;
  bad.Spacing.x = 0.0;
  EXPECT_EQ(txk::VolumeFootprintWidth(txk::VolumeTransform(bad), 1.0), 0.0);
}

TEST(VolumeFootprint, LevelOfDetailIsLog2PlusBiasClamped)
{
  EXPECT_DOUBLE_EQ(txk::VolumeLevelOfDetail(4.0, 9, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(txk::VolumeLevelOfDetail(4.0, 9, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(txk::VolumeLevelOfDetail(4.0, 9, -3.0), 0.0);
  EXPECT_DOUBLE_EQ(txk::VolumeLevelOfDetail(0.5, 9, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(txk::VolumeLevelOfDetail(1024.0, 9, 0.0), 8.0);
  EXPECT_NEAR(txk::VolumeLevelOfDetail(3.0, 9, 0.0), std::log2(3.0), 1e-15);
}

} // namespace

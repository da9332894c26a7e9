// vtkTxkApplyTexture and vtkTxkTextureRenderer: sampled values against hand-computed texels, wrap and
// application modes, sRGB handling, the three footprint sources, caching, and bad input.
#include "TxkBadInput.h"
#include "TxkMessageCatcher.h"

#include "vtkTxkApplyTexture.h"
#include "vtkTxkTextureRenderer.h"

#include "txk/MipPyramid.h"
#include "txk/TextureSampler.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace
{

// The IEC 61966-2-1 decoding, written out here independently of the kernel.
double DecodeSRGB(double e)
{
  return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
}

// A byte image w x h with c components; texel (x, y) channel k = value(x, y, k).
template <typename F>
vtkSmartPointer<vtkImageData> ByteImage(int w, int h, int c, F value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  vtkNew<vtkUnsignedCharArray> scalars;
  scalars->SetNumberOfComponents(c);
  scalars->SetNumberOfTuples(w * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int k = 0; k < c; ++k)
      {
        scalars->SetTypedComponent(y * w + x, k, static_cast<unsigned char>(value(x, y, k)));
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

template <typename F>
vtkSmartPointer<vtkImageData> FloatImage(int w, int h, int c, F value)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  vtkNew<vtkFloatArray> scalars;
  scalars->SetNumberOfComponents(c);
  scalars->SetNumberOfTuples(w * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int k = 0; k < c; ++k)
      {
        scalars->SetTypedComponent(y * w + x, k, static_cast<float>(value(x, y, k)));
      }
    }
  }
  image->GetPointData()->SetScalars(scalars);
  return image;
}

// The 4 x 2 RGB test texture: every channel of every texel differs.
int Texel4x2(int x, int y, int k)
{
  return 10 + 40 * x + 100 * y + 7 * k;
}

// Points on the plane z = 0 (one vertex cell each) with the given texture coordinates.
vtkSmartPointer<vtkPolyData> PointsWithUV(const std::vector<std::pair<double, double>>& uvs)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetName("UV");
  tcoords->SetNumberOfComponents(2);
  vtkNew<vtkCellArray> verts;
  for (const auto& uv : uvs)
  {
    const vtkIdType id = points->InsertNextPoint(uv.first, uv.second, 0.0);
    tcoords->InsertNextTuple2(uv.first, uv.second);
    verts->InsertNextCell(1, &id);
  }
  poly->SetPoints(points);
  poly->SetVerts(verts);
  poly->GetPointData()->SetTCoords(tcoords);
  return poly;
}

vtkDataArray* Result(vtkDataSet* out, const char* name = "TextureColor")
{
  return out->GetPointData()->GetArray(name);
}

// A 1-texel checkerboard of n x n: 0 and 255.
vtkSmartPointer<vtkImageData> Checker(int n)
{
  return ByteImage(n, n, 1, [](int x, int y, int) { return (x + y) % 2 ? 255 : 0; });
}

TEST(TxkApplyTexture, PointSamplingGivesTheTexelUnderUV)
{
  auto texture = ByteImage(4, 2, 3, Texel4x2);
  // (u, v) -> texel (floor(4u), floor(2v)).
  auto mesh = PointsWithUV({ { 0.125, 0.25 }, { 0.3, 0.9 }, { 0.99, 0.01 }, { 0.5, 0.5 } });
  const int expected[4][2] = { { 0, 0 }, { 1, 1 }, { 3, 0 }, { 2, 1 } };
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(mesh);
  apply->SetTextureData(texture);
  apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
  apply->SetTextureColorSpace(vtkTxkApplyTexture::LINEAR);
  apply->Update();
  vtkDataArray* colors = Result(apply->GetOutput());
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetNumberOfComponents(), 3);
  EXPECT_EQ(colors->GetDataType(), VTK_FLOAT);
  for (int p = 0; p < 4; ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(colors->GetComponent(p, k), Texel4x2(expected[p][0], expected[p][1], k) / 255.0, 1e-6)
        << "point " << p << " channel " << k;
    }
  }
  // The input's texture coordinates and points pass through.
  EXPECT_EQ(apply->GetOutput()->GetNumberOfPoints(), 4);
  EXPECT_NE(apply->GetOutput()->GetPointData()->GetTCoords(), nullptr);
}

// An OutputArrayName naming an input array replaces that array, without its role: with the
// name of the input's texture coordinates, the colours were the output's texture coordinates.
TEST(TxkApplyTexture, AnOutputNamedAsAnInputArrayReplacesItWithoutItsRole)
{
  auto mesh = PointsWithUV({ { 0.125, 0.25 }, { 0.3, 0.9 } });
  vtkNew<vtkFloatArray> other;
  other->SetName("Other");
  other->SetNumberOfTuples(2);
  other->FillValue(7.0f);
  mesh->GetPointData()->AddArray(other);
  for (const char* name : { "UV", "Other" })
  {
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(mesh);
    apply->SetTextureData(ByteImage(4, 2, 3, Texel4x2));
    apply->SetOutputArrayName(name);
    apply->Update();
    vtkPointData* out = apply->GetOutput()->GetPointData();
    ASSERT_NE(out->GetArray(name), nullptr) << name;
    EXPECT_EQ(out->GetArray(name)->GetNumberOfComponents(), 3) << name;
    EXPECT_EQ(out->GetNumberOfArrays(), 2) << name;
    const bool replacedTheCoordinates = std::string(name) == "UV";
    EXPECT_EQ(out->GetTCoords() == nullptr, replacedTheCoordinates) << name;
    if (!replacedTheCoordinates)
    {
      EXPECT_EQ(out->GetTCoords()->GetNumberOfComponents(), 2);
    }
  }
}

// A 1 x N image is a column: v walks along it (it was taken for an N x 1 row). Images in the
// xz and yz planes have z as their v axis.
TEST(TxkApplyTexture, ImagesOneTexelWideOrInOtherPlanesKeepTheirAxes)
{
  const int n = 5;
  auto level = [](int i) { return 10 + 50 * i; };
  struct Case
  {
    int Dims[3];
    bool AlongV;
  };
  const Case cases[] = { { { 1, n, 1 }, true }, { { n, 1, 1 }, false }, { { 1, 1, n }, true },
    { { n, 1, 1 }, false }, { { 1, n, 1 }, true } };
  for (const Case& c : cases)
  {
    auto texture = ByteImage(c.Dims[0] * c.Dims[1] * c.Dims[2], 1, 1,
      [&level](int x, int, int) { return level(x); });
    texture->SetDimensions(c.Dims[0], c.Dims[1], c.Dims[2]);
    std::vector<std::pair<double, double>> uvs;
    for (int i = 0; i < n; ++i)
    {
      const double along = (i + 0.5) / n;
      uvs.emplace_back(c.AlongV ? 0.5 : along, c.AlongV ? along : 0.5);
    }
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(PointsWithUV(uvs));
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
    apply->SetTextureColorSpace(vtkTxkApplyTexture::LINEAR);
    apply->Update();
    vtkDataArray* colors = Result(apply->GetOutput());
    ASSERT_NE(colors, nullptr);
    for (int i = 0; i < n; ++i)
    {
      EXPECT_NEAR(colors->GetComponent(i, 0), level(i) / 255.0, 1e-6)
        << c.Dims[0] << " x " << c.Dims[1] << " x " << c.Dims[2] << ", texel " << i;
    }
  }
  // A 3 x 2 image in the yz plane: y is u, z is v.
  auto yz = ByteImage(6, 1, 1, [](int x, int, int) { return 20 * x; });
  yz->SetDimensions(1, 3, 2);
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(PointsWithUV({ { 0.9, 0.25 }, { 0.1, 0.75 } }));
  apply->SetTextureData(yz);
  apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
  apply->SetTextureColorSpace(vtkTxkApplyTexture::LINEAR);
  apply->Update();
  vtkDataArray* colors = Result(apply->GetOutput());
  ASSERT_NE(colors, nullptr);
  EXPECT_NEAR(colors->GetComponent(0, 0), 20 * 2 / 255.0, 1e-6); // y 2, z 0: point 2
  EXPECT_NEAR(colors->GetComponent(1, 0), 20 * 3 / 255.0, 1e-6); // y 0, z 1: point 3
}

TEST(TxkApplyTexture, BilinearIsTheLerpOfTheFourSurroundingTexels)
{
  auto texture = ByteImage(4, 2, 3, Texel4x2);
  // u = 0.3: x = 4u - 0.5 = 0.7 -> texels 0, 1 with weights 0.3, 0.7; v = 0.6: y = 0.7 -> rows 0, 1.
  auto mesh = PointsWithUV({ { 0.3, 0.6 } });
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(mesh);
  apply->SetTextureData(texture);
  apply->SetFilterMethod(vtkTxkApplyTexture::BILINEAR);
  apply->SetTextureColorSpace(vtkTxkApplyTexture::LINEAR);
  apply->Update();
  vtkDataArray* colors = Result(apply->GetOutput());
  ASSERT_NE(colors, nullptr);
  for (int k = 0; k < 3; ++k)
  {
    const double bottom = 0.3 * Texel4x2(0, 0, k) + 0.7 * Texel4x2(1, 0, k);
    const double top = 0.3 * Texel4x2(0, 1, k) + 0.7 * Texel4x2(1, 1, k);
    EXPECT_NEAR(colors->GetComponent(0, k), (0.3 * bottom + 0.7 * top) / 255.0, 1e-5);
  }
}

TEST(TxkApplyTexture, EachWrapModeMapsOutsideCoordinates)
{
  auto texture = ByteImage(4, 2, 3, Texel4x2);
  // u = 1.1 -> texel index 4, u = 1.3 -> 5, u = -0.1 -> -1; v = 0.25 -> row 0.
  auto mesh = PointsWithUV({ { 1.1, 0.25 }, { 1.3, 0.25 }, { -0.1, 0.25 } });
  struct Case
  {
    int Mode;
    int Texels[3]; // -1: the border colour
  };
  const Case cases[] = { { vtkTxkApplyTexture::CLAMP, { 3, 3, 0 } },
    { vtkTxkApplyTexture::REPEAT, { 0, 1, 3 } }, { vtkTxkApplyTexture::MIRROR, { 3, 2, 0 } },
    { vtkTxkApplyTexture::BORDER, { -1, -1, -1 } } };
  for (const Case& c : cases)
  {
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(mesh);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
    apply->SetTextureColorSpace(vtkTxkApplyTexture::LINEAR);
    apply->SetWrapU(c.Mode);
    apply->SetWrapV(vtkTxkApplyTexture::CLAMP);
    apply->SetBorderColor(0.25, 0.5, 0.75, 1.0);
    apply->Update();
    vtkDataArray* colors = Result(apply->GetOutput());
    ASSERT_NE(colors, nullptr);
    for (int p = 0; p < 3; ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        const double expected =
          c.Texels[p] < 0 ? 0.25 * (k + 1) : Texel4x2(c.Texels[p], 0, k) / 255.0;
        EXPECT_NEAR(colors->GetComponent(p, k), expected, 1e-6)
          << "wrap " << c.Mode << " point " << p << " channel " << k;
      }
    }
  }
}

TEST(TxkApplyTexture, NaNTextureCoordinatesGiveTheBorderColourWithoutError)
{
  auto texture = ByteImage(4, 2, 3, Texel4x2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto mesh = PointsWithUV({ { nan, 0.5 }, { 0.5, nan } });
  TxkMessageCatcher messages;
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(mesh);
  apply->SetTextureData(texture);
  apply->SetFilterMethod(vtkTxkApplyTexture::EWA);
  apply->SetBorderColor(0.1, 0.2, 0.3, 0.4);
  apply->Update();
  EXPECT_TRUE(messages.Errors().empty()) << messages.AllErrors();
  vtkDataArray* colors = Result(apply->GetOutput());
  ASSERT_NE(colors, nullptr);
  for (int p = 0; p < 2; ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(colors->GetComponent(p, k), 0.1 * (k + 1), 1e-6);
    }
  }
}

TEST(TxkApplyTexture, ApplicationModesFollowTheTextureEnvironmentEquations)
{
  // RGBA texture, one texel: Ct = (0.2, 0.6, 1.0), At = 0.5 (linear values).
  auto texture = FloatImage(1, 1, 4, [](int, int, int k) { return k < 3 ? 0.2 + 0.4 * k : 0.5; });
  auto mesh = PointsWithUV({ { 0.5, 0.5 } });
  const double cf[4] = { 0.5, 0.25, 0.8, 0.9 }, cc[3] = { 1.0, 0.0, 0.5 };
  const double ct[3] = { 0.2, 0.6, 1.0 }, at = 0.5;
  struct Case
  {
    int Mode;
    double Rgba[4];
  };
  std::vector<Case> cases;
  Case decal{ vtkTxkApplyTexture::DECAL, {} }, modulate{ vtkTxkApplyTexture::MODULATE, {} },
    blend{ vtkTxkApplyTexture::BLEND, {} }, add{ vtkTxkApplyTexture::ADD, {} };
  for (int k = 0; k < 3; ++k)
  {
    decal.Rgba[k] = cf[k] * (1 - at) + ct[k] * at;
    modulate.Rgba[k] = cf[k] * ct[k];
    blend.Rgba[k] = cf[k] * (1 - ct[k]) + cc[k] * ct[k];
    add.Rgba[k] = std::min(1.0, cf[k] + ct[k]);
  }
  decal.Rgba[3] = cf[3];
  modulate.Rgba[3] = blend.Rgba[3] = add.Rgba[3] = cf[3] * at;
  for (const Case& c : { decal, modulate, blend, add })
  {
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(mesh);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
    apply->SetApplicationMode(c.Mode);
    apply->SetSurfaceColor(cf[0], cf[1], cf[2], cf[3]);
    apply->SetBlendColor(cc[0], cc[1], cc[2]);
    apply->Update();
    vtkDataArray* colors = Result(apply->GetOutput());
    ASSERT_NE(colors, nullptr);
    ASSERT_EQ(colors->GetNumberOfComponents(), 4);
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_NEAR(colors->GetComponent(0, k), c.Rgba[k], 1e-6) << "mode " << c.Mode << " channel " << k;
    }
  }
}

TEST(TxkApplyTexture, SurfaceColourArraysOfBytesAreSRGB)
{
  auto texture = FloatImage(1, 1, 3, [](int, int, int) { return 0.5; });
  auto mesh = PointsWithUV({ { 0.5, 0.5 }, { 0.2, 0.2 } });
  vtkNew<vtkUnsignedCharArray> surface;
  surface->SetName("Surface");
  surface->SetNumberOfComponents(3);
  surface->InsertNextTuple3(255, 128, 0);
  surface->InsertNextTuple3(64, 200, 10);
  mesh->GetPointData()->AddArray(surface);
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(mesh);
  apply->SetTextureData(texture);
  apply->SetApplicationMode(vtkTxkApplyTexture::MODULATE);
  apply->SetSurfaceColorArrayName("Surface");
  apply->Update();
  vtkDataArray* colors = Result(apply->GetOutput());
  ASSERT_NE(colors, nullptr);
  for (int p = 0; p < 2; ++p)
  {
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_NEAR(colors->GetComponent(p, k), 0.5 * DecodeSRGB(surface->GetComponent(p, k) / 255.0), 1e-5);
    }
    EXPECT_NEAR(colors->GetComponent(p, 3), 1.0, 1e-6);
  }
}

TEST(TxkApplyTexture, SRGBTexturesAreLinearisedUnlessTheyAreData)
{
  // RGBA bytes; alpha 128 must never be decoded.
  auto texture = ByteImage(2, 1, 4, [](int x, int, int k) { return k == 3 ? 128 : 30 + 90 * x + 50 * k; });
  vtkNew<vtkIntArray> flag;
  flag->SetName("IsSRGB");
  flag->InsertNextValue(1);
  texture->GetFieldData()->AddArray(flag);
  auto mesh = PointsWithUV({ { 0.25, 0.5 }, { 0.75, 0.5 } });

  auto run = [&](int space, int encoding) {
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(mesh);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
    apply->SetTextureColorSpace(space);
    apply->SetOutputEncoding(encoding);
    apply->Update();
    vtkSmartPointer<vtkDataArray> colors = Result(apply->GetOutput());
    return colors;
  };
  auto automatic = run(vtkTxkApplyTexture::AUTOMATIC, vtkTxkApplyTexture::LINEAR_FLOAT);
  auto data = run(vtkTxkApplyTexture::DATA, vtkTxkApplyTexture::LINEAR_FLOAT);
  auto linear = run(vtkTxkApplyTexture::LINEAR, vtkTxkApplyTexture::LINEAR_FLOAT);
  auto displaySRGB = run(vtkTxkApplyTexture::AUTOMATIC, vtkTxkApplyTexture::SRGB_8BIT);
  auto displayData = run(vtkTxkApplyTexture::DATA, vtkTxkApplyTexture::SRGB_8BIT);
  ASSERT_TRUE(automatic && data && linear && displaySRGB && displayData);
  EXPECT_EQ(displaySRGB->GetDataType(), VTK_UNSIGNED_CHAR);
  for (int p = 0; p < 2; ++p)
  {
    for (int k = 0; k < 4; ++k)
    {
      const int byte = k == 3 ? 128 : 30 + 90 * p + 50 * k;
      const double raw = byte / 255.0;
      EXPECT_NEAR(automatic->GetComponent(p, k), k == 3 ? raw : DecodeSRGB(raw), 1e-5);
      EXPECT_NEAR(data->GetComponent(p, k), raw, 1e-6);
      EXPECT_NEAR(linear->GetComponent(p, k), raw, 1e-6);
      // Decoding then encoding for display, or quantising data, gives the original bytes back.
      EXPECT_EQ(displaySRGB->GetComponent(p, k), byte);
      EXPECT_EQ(displayData->GetComponent(p, k), byte);
    }
  }
}

TEST(TxkApplyTexture, FloatTexturesAreUsedAsGiven)
{
  auto texture = FloatImage(2, 2, 1, [](int x, int y, int) { return -3.5 + 10.0 * x + 100.0 * y; });
  auto mesh = PointsWithUV({ { 0.25, 0.25 }, { 0.75, 0.75 } });
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(mesh);
  apply->SetTextureData(texture);
  apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
  apply->Update();
  vtkDataArray* colors = Result(apply->GetOutput());
  ASSERT_NE(colors, nullptr);
  EXPECT_NEAR(colors->GetComponent(0, 0), -3.5, 1e-6);
  EXPECT_NEAR(colors->GetComponent(1, 0), 106.5, 1e-5);
}

// Footprint (a): derivative arrays. On the 1-texel checkerboard of 8, a footprint of one texel keeps
// level 0 (texel centres give 0 or 1), two texels select level 1 (0.5 everywhere).
TEST(TxkApplyTexture, DerivativeArraysSelectTheMipLevel)
{
  auto texture = Checker(8);
  std::vector<std::pair<double, double>> uvs;
  for (int i = 0; i < 8; ++i)
  {
    uvs.push_back({ (i + 0.5) / 8.0, (2 * (i % 4) + 0.5) / 8.0 });
  }
  auto mesh = PointsWithUV(uvs);
  vtkNew<vtkFloatArray> dx, dy;
  dx->SetName("dUVdx");
  dy->SetName("dUVdy");
  dx->SetNumberOfComponents(2);
  dy->SetNumberOfComponents(2);
  dx->SetNumberOfTuples(8);
  dy->SetNumberOfTuples(8);
  mesh->GetPointData()->AddArray(dx);
  mesh->GetPointData()->AddArray(dy);
  for (const double texels : { 1.0, 2.0, 8.0 })
  {
    for (int i = 0; i < 8; ++i)
    {
      dx->SetTuple2(i, texels / 8.0, 0.0);
      dy->SetTuple2(i, 0.0, texels / 8.0);
    }
    dx->Modified();
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(mesh);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::TRILINEAR);
    apply->SetTextureColorSpace(vtkTxkApplyTexture::DATA);
    apply->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_DERIVATIVE_ARRAYS);
    apply->Update();
    vtkDataArray* colors = Result(apply->GetOutput());
    ASSERT_NE(colors, nullptr);
    for (int i = 0; i < 8; ++i)
    {
      const int x = i, y = 2 * (i % 4);
      const double expected = texels == 1.0 ? ((x + y) % 2 ? 1.0 : 0.0) : 0.5;
      EXPECT_NEAR(colors->GetComponent(i, 0), expected, 1e-5) << texels << " texels, point " << i;
    }
    vtkFieldData* fd = apply->GetOutput()->GetFieldData();
    ASSERT_NE(fd->GetArray("TextureLevels"), nullptr);
    EXPECT_EQ(fd->GetArray("TextureLevels")->GetComponent(0, 0), 4);
    EXPECT_GE(fd->GetArray("TextureLevelsBuilt")->GetComponent(0, 0), 1 + std::log2(texels));
  }
}

// ProbeWeights reaches the kernel: each weighting gives exactly what txk::Sample gives with it, and the
// two differ on a sinusoid seen through a footprint 12 texels long.
TEST(TxkApplyTexture, AnisotropicProbeWeightsAreTheKernels)
{
  constexpr int n = 32;
  auto value = [](int x, int, int) { return 127.5 + 127.0 * std::sin(2.0 * 3.14159265358979 * x / 9.0); };
  auto texture = ByteImage(n, n, 1, value);
  std::vector<std::uint8_t> bytes(n * n);
  for (int y = 0; y < n; ++y)
  {
    for (int x = 0; x < n; ++x)
    {
      bytes[y * n + x] = static_cast<std::uint8_t>(value(x, y, 0));
    }
  }
  const txk::MipPyramid pyramid(txk::TextureImage::FromUInt8(bytes.data(), n, n, 1, txk::ColorEncoding::Linear));

  std::vector<std::pair<double, double>> uvs;
  for (int i = 0; i < 16; ++i)
  {
    uvs.push_back({ (i + 0.3) / 16.0, 0.5 });
  }
  auto mesh = PointsWithUV(uvs);
  vtkNew<vtkFloatArray> dx, dy;
  dx->SetName("dUVdx");
  dy->SetName("dUVdy");
  dx->SetNumberOfComponents(2);
  dy->SetNumberOfComponents(2);
  for (std::size_t i = 0; i < uvs.size(); ++i)
  {
    dx->InsertNextTuple2(12.0 / n, 0.0);
    dy->InsertNextTuple2(0.0, 1.0 / n);
  }
  mesh->GetPointData()->AddArray(dx);
  mesh->GetPointData()->AddArray(dy);

  std::vector<float> results[2];
  for (const int weights : { vtkTxkApplyTexture::PROBES_BOX, vtkTxkApplyTexture::PROBES_GAUSSIAN })
  {
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(mesh);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::ANISOTROPIC);
    apply->SetTextureColorSpace(vtkTxkApplyTexture::DATA);
    apply->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_DERIVATIVE_ARRAYS);
    apply->SetProbeWeights(weights);
    apply->Update();
    vtkDataArray* colors = Result(apply->GetOutput());
    ASSERT_NE(colors, nullptr);

    txk::SampleOptions options;
    options.Method = txk::FilterMethod::Anisotropic;
    options.ProbeWeights =
      weights == vtkTxkApplyTexture::PROBES_GAUSSIAN ? txk::ProbeWeighting::Gaussian : txk::ProbeWeighting::Box;
    for (std::size_t i = 0; i < uvs.size(); ++i)
    {
      txk::Footprint footprint;
      footprint.dUVdx = { 12.0 / n, 0.0 };
      footprint.dUVdy = { 0.0, 1.0 / n };
      float expected = 0.0f;
      txk::Sample(pyramid, options, { uvs[i].first, uvs[i].second }, footprint, &expected);
      EXPECT_FLOAT_EQ(colors->GetComponent(i, 0), expected) << "weights " << weights << ", point " << i;
      results[weights].push_back(static_cast<float>(colors->GetComponent(i, 0)));
    }
  }
  double largestDifference = 0.0;
  for (std::size_t i = 0; i < uvs.size(); ++i)
  {
    largestDifference = std::max(largestDifference, std::abs(double(results[0][i]) - results[1][i]));
  }
  EXPECT_GT(largestDifference, 1e-3);
}

// A plane z = 0 of 8 x 8 quads over [0, 1]^2 whose vertices sit on texel centres of a 16-texel
// checkerboard: uv = (x, y) + 1/32.
vtkSmartPointer<vtkPolyData> GridPlane(bool withJacobian, double jacobianScale = 1.0)
{
  vtkNew<vtkPlaneSource> source;
  source->SetResolution(8, 8);
  source->SetOrigin(0, 0, 0);
  source->SetPoint1(1, 0, 0);
  source->SetPoint2(0, 1, 0);
  source->Update();
  auto plane = vtkSmartPointer<vtkPolyData>::New();
  plane->DeepCopy(source->GetOutput());
  vtkNew<vtkFloatArray> uv;
  uv->SetName("UV");
  uv->SetNumberOfComponents(2);
  uv->SetNumberOfTuples(plane->GetNumberOfPoints());
  vtkNew<vtkFloatArray> jacobian;
  jacobian->SetName("TCoordsJacobian");
  jacobian->SetNumberOfComponents(6);
  jacobian->SetNumberOfTuples(plane->GetNumberOfPoints());
  for (vtkIdType id = 0; id < plane->GetNumberOfPoints(); ++id)
  {
    const double* p = plane->GetPoint(id);
    uv->SetTuple2(id, p[0] + 1.0 / 32.0, p[1] + 1.0 / 32.0);
    const double j[6] = { jacobianScale, 0, 0, 0, jacobianScale, 0 };
    jacobian->SetTuple(id, j);
  }
  plane->GetPointData()->SetTCoords(uv);
  if (withJacobian)
  {
    plane->GetPointData()->AddArray(jacobian);
  }
  return plane;
}

// The checkerboard value at a grid vertex: texel (2i, 2j) is white when 2i + 2j is odd: never.
bool IsInteriorVertex(const double* p)
{
  return p[0] > 0.01 && p[0] < 0.99 && p[1] > 0.01 && p[1] < 0.99;
}

// Footprint (b): the Jacobian with a sample spacing. J = identity/… gives a footprint of spacing in u
// and v: 1/32 is half a texel (level 0), 1/8 is two texels (level 1).
TEST(TxkApplyTexture, JacobianFootprintScalesWithTheSampleSpacing)
{
  auto texture = ByteImage(16, 16, 1, [](int x, int y, int) { return (x / 2 + y) % 2 ? 255 : 0; });
  auto plane = GridPlane(true);
  for (const double spacing : { 1.0 / 32.0, 1.0 / 8.0 })
  {
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(plane);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::TRILINEAR);
    apply->SetTextureColorSpace(vtkTxkApplyTexture::DATA);
    apply->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_JACOBIAN);
    apply->SetSampleSpacing(spacing);
    apply->Update();
    vtkDataArray* colors = Result(apply->GetOutput());
    ASSERT_NE(colors, nullptr);
    for (vtkIdType id = 0; id < plane->GetNumberOfPoints(); ++id)
    {
      const double* p = plane->GetPoint(id);
      const int x = static_cast<int>(std::lround(p[0] * 16)), y = static_cast<int>(std::lround(p[1] * 16));
      const double level0 = (x / 2 + y) % 2 ? 1.0 : 0.0;
      EXPECT_NEAR(colors->GetComponent(id, 0), spacing < 0.1 ? level0 : 0.5, 1e-5)
        << "spacing " << spacing << " point " << id;
    }
  }
}

// Jacobians far from 1 (their squares overflow or vanish) give the footprint they give at 1 with
// the spacing scaled back, infinite ones the coarsest level, NaN entries count as 0 (the
// kernel's rules for derivatives, txk/Footprint.h). A gradient of 1e200 read as none: level 0.
TEST(TxkApplyTexture, JacobiansOfAnyMagnitudeGiveTheirFootprint)
{
  auto texture = ByteImage(32, 32, 1, [](int x, int y, int) { return (x * 37 + y * 91) % 256; });
  auto mesh = PointsWithUV({ { 0.3, 0.7 }, { 0.55, 0.15 }, { 0.9, 0.42 } });
  double skew[6] = { 0.8, 0.3, 0.1, -0.2, 1.5, 0.4 };
  // The filtered values for a Jacobian of `skew` times `scale` at a spacing (du/dz NaN with
  // nanEntry).
  auto sample = [&](double scale, double spacing, int method, bool nanEntry = false) {
    auto input = vtkSmartPointer<vtkPolyData>::New();
    input->DeepCopy(mesh);
    vtkNew<vtkDoubleArray> jacobian;
    jacobian->SetName("TCoordsJacobian");
    jacobian->SetNumberOfComponents(6);
    jacobian->SetNumberOfTuples(input->GetNumberOfPoints());
    for (vtkIdType id = 0; id < input->GetNumberOfPoints(); ++id)
    {
      for (int k = 0; k < 6; ++k)
      {
        jacobian->SetComponent(id, k, skew[k] * scale);
      }
      if (nanEntry)
      {
        jacobian->SetComponent(id, 2, std::nan(""));
      }
    }
    input->GetPointData()->AddArray(jacobian);
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(input);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(method);
    apply->SetTextureColorSpace(vtkTxkApplyTexture::DATA);
    apply->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_JACOBIAN);
    apply->SetSampleSpacing(spacing);
    apply->Update();
    std::vector<double> values;
    if (vtkDataArray* colors = Result(apply->GetOutput()))
    {
      for (vtkIdType id = 0; id < colors->GetNumberOfTuples(); ++id)
      {
        values.push_back(colors->GetComponent(id, 0));
      }
    }
    return values;
  };
  double mean = 0.0;
  for (vtkIdType t = 0; t < 32 * 32; ++t)
  {
    mean += texture->GetPointData()->GetScalars()->GetComponent(t, 0) / 255.0 / (32 * 32);
  }
  for (const int method : { vtkTxkApplyTexture::TRILINEAR, vtkTxkApplyTexture::EWA })
  {
    const std::vector<double> reference = sample(1.0, 0.05, method);
    ASSERT_EQ(reference.size(), 3u);
    // Powers of two scale exactly: the same footprint, the same bits.
    for (const int e : { -1000, -600, 600, 1000 })
    {
      EXPECT_EQ(sample(std::ldexp(1.0, e), std::ldexp(0.05, -e), method), reference)
        << "method " << method << ", J times 2^" << e;
    }
    const std::vector<double> finest = sample(0.0, 0.05, method);
    EXPECT_EQ(sample(1e-300, 0.05, method), finest) << "method " << method;
    for (const double scale : { 1e200, 1e300, std::numeric_limits<double>::infinity() })
    {
      const std::vector<double> values = sample(scale, 0.05, method);
      ASSERT_EQ(values.size(), 3u);
      for (const double value : values)
      {
        EXPECT_NEAR(value, mean, 1e-4) << "method " << method << ", J times " << scale;
      }
    }
    // A NaN entry counts as 0: J with du/dz = 0.
    const std::vector<double> withNaN = sample(1.0, 0.05, method, true);
    const double saved = skew[2];
    skew[2] = 0.0;
    EXPECT_EQ(withNaN, sample(1.0, 0.05, method)) << "method " << method;
    skew[2] = saved;
  }
}

// With a skew Jacobian the footprint is J applied to the tangent frame (grad u projected, n x that):
// the same numbers given as derivative arrays must give the same EWA result.
TEST(TxkApplyTexture, JacobianFootprintEqualsTheDerivativesItImplies)
{
  auto texture = ByteImage(32, 32, 1, [](int x, int y, int) { return (x * 37 + y * 91) % 256; });
  auto mesh = PointsWithUV({ { 0.3, 0.7 }, { 0.55, 0.15 }, { 0.9, 0.42 } });
  const double gu[3] = { 0.8, 0.3, 0.0 }, gv[3] = { -0.2, 1.5, 0.0 }, spacing = 0.05;
  // Tangent plane z = 0 (the gradients' cross product): t1 = gu / |gu|, t2 = z x t1.
  const double len = std::hypot(gu[0], gu[1]);
  const double t1[2] = { gu[0] / len, gu[1] / len }, t2[2] = { -t1[1], t1[0] };
  const double dudx = spacing * (gu[0] * t1[0] + gu[1] * t1[1]), dvdx = spacing * (gv[0] * t1[0] + gv[1] * t1[1]);
  const double dudy = spacing * (gu[0] * t2[0] + gu[1] * t2[1]), dvdy = spacing * (gv[0] * t2[0] + gv[1] * t2[1]);
  vtkNew<vtkFloatArray> jacobian, dx, dy;
  jacobian->SetName("TCoordsJacobian");
  jacobian->SetNumberOfComponents(6);
  dx->SetName("dUVdx");
  dx->SetNumberOfComponents(2);
  dy->SetName("dUVdy");
  dy->SetNumberOfComponents(2);
  for (int p = 0; p < 3; ++p)
  {
    jacobian->InsertNextTuple6(gu[0], gu[1], gu[2], gv[0], gv[1], gv[2]);
    dx->InsertNextTuple2(dudx, dvdx);
    dy->InsertNextTuple2(dudy, dvdy);
  }
  mesh->GetPointData()->AddArray(jacobian);
  mesh->GetPointData()->AddArray(dx);
  mesh->GetPointData()->AddArray(dy);
  auto run = [&](int source) {
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(mesh);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::EWA);
    apply->SetTextureColorSpace(vtkTxkApplyTexture::DATA);
    apply->SetFootprintSource(source);
    apply->SetSampleSpacing(spacing);
    apply->Update();
    vtkSmartPointer<vtkDataArray> colors = Result(apply->GetOutput());
    return colors;
  };
  auto fromJacobian = run(vtkTxkApplyTexture::FOOTPRINT_JACOBIAN);
  auto fromArrays = run(vtkTxkApplyTexture::FOOTPRINT_DERIVATIVE_ARRAYS);
  auto without = run(vtkTxkApplyTexture::FOOTPRINT_NONE);
  ASSERT_TRUE(fromJacobian && fromArrays && without);
  double largestChange = 0;
  for (int p = 0; p < 3; ++p)
  {
    EXPECT_NEAR(fromJacobian->GetComponent(p, 0), fromArrays->GetComponent(p, 0), 1e-5);
    largestChange = std::max(largestChange,
      std::abs(fromJacobian->GetComponent(p, 0) - without->GetComponent(p, 0)));
  }
  EXPECT_GT(largestChange, 0.01) << "the footprint must matter on this noisy texture";
}

// Footprint (c): the mesh's 1-ring. Interior vertices of the grid have a ring spanning two edges
// (1/4 in u and v); with SampleSpacing 0 the footprint is one edge, 2 texels: level 1. A spacing of
// a quarter edge keeps level 0.
TEST(TxkApplyTexture, MeshFootprintFollowsTheOneRingAndTheSpacing)
{
  auto texture = ByteImage(16, 16, 1, [](int x, int y, int) { return (x / 2 + y) % 2 ? 255 : 0; });
  auto plane = GridPlane(false);
  for (const double spacing : { 0.0, 1.0 / 32.0 })
  {
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(plane);
    apply->SetTextureData(texture);
    apply->SetFilterMethod(vtkTxkApplyTexture::MIP_NEAREST_LEVEL_BILINEAR);
    apply->SetTextureColorSpace(vtkTxkApplyTexture::DATA);
    apply->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_MESH);
    apply->SetSampleSpacing(spacing);
    apply->Update();
    vtkDataArray* colors = Result(apply->GetOutput());
    ASSERT_NE(colors, nullptr);
    int interior = 0;
    for (vtkIdType id = 0; id < plane->GetNumberOfPoints(); ++id)
    {
      const double* p = plane->GetPoint(id);
      if (!IsInteriorVertex(p))
      {
        continue;
      }
      ++interior;
      const int x = static_cast<int>(std::lround(p[0] * 16)), y = static_cast<int>(std::lround(p[1] * 16));
      const double level0 = (x / 2 + y) % 2 ? 1.0 : 0.0;
      EXPECT_NEAR(colors->GetComponent(id, 0), spacing > 0 ? level0 : 0.5, 1e-5)
        << "spacing " << spacing << " point " << id;
    }
    EXPECT_EQ(interior, 49);
  }
}

TEST(TxkApplyTexture, CellsSampleAtTheMeanUVOfTheirPoints)
{
  // Texel (x, y) of an 8 x 8 float texture holds x + 8y; grid cell (i, j) has mean uv at the centre
  // of texel (i, j).
  auto texture = FloatImage(8, 8, 1, [](int x, int y, int) { return x + 8.0 * y; });
  vtkNew<vtkPlaneSource> source;
  source->SetResolution(8, 8);
  source->SetOrigin(0, 0, 0);
  source->SetPoint1(1, 0, 0);
  source->SetPoint2(0, 1, 0);
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputConnection(source->GetOutputPort());
  apply->SetTextureData(texture);
  apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
  apply->SetOutputAssociation(vtkTxkApplyTexture::CELLS);
  apply->SetOutputArrayName("Sampled");
  apply->Update();
  vtkDataSet* out = apply->GetOutput();
  vtkDataArray* colors = out->GetCellData()->GetArray("Sampled");
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("Sampled"), nullptr);
  ASSERT_EQ(colors->GetNumberOfTuples(), 64);
  for (vtkIdType cell = 0; cell < 64; ++cell)
  {
    double bounds[6];
    out->GetCellBounds(cell, bounds);
    const int i = static_cast<int>(bounds[0] * 8 + 0.5), j = static_cast<int>(bounds[2] * 8 + 0.5);
    EXPECT_NEAR(colors->GetComponent(cell, 0), i + 8.0 * j, 1e-6) << "cell " << cell;
  }
}

TEST(TxkApplyTexture, ThePyramidIsKeptWhileTheImageIsUnchanged)
{
  auto texture = Checker(8);
  auto mesh = PointsWithUV({ { 0.5, 0.5 } });
  vtkNew<vtkTxkApplyTexture> apply;
  apply->SetInputData(mesh);
  apply->SetTextureData(texture);
  apply->SetFilterMethod(vtkTxkApplyTexture::POINT);
  apply->Update();
  vtkFieldData* fd = apply->GetOutput()->GetFieldData();
  ASSERT_NE(fd->GetArray("TextureLevelsBuilt"), nullptr);
  EXPECT_EQ(fd->GetArray("TextureLevelsBuilt")->GetComponent(0, 0), 1); // point sampling: level 0 only
  EXPECT_EQ(fd->GetArray("TextureMemoryBytes")->GetComponent(0, 0), 8 * 8 * 1 * sizeof(float));
  EXPECT_EQ(apply->GetNumberOfPyramidBuilds(), 1);
  apply->SetFilterMethod(vtkTxkApplyTexture::BILINEAR); // a new execution, the same texture
  apply->Update();
  EXPECT_EQ(apply->GetNumberOfPyramidBuilds(), 1);
  texture->Modified();
  apply->Update();
  EXPECT_EQ(apply->GetNumberOfPyramidBuilds(), 2);
  apply->SetTextureColorSpace(vtkTxkApplyTexture::DATA);
  apply->Update();
  EXPECT_EQ(apply->GetNumberOfPyramidBuilds(), 3);
}

// Bad input: exactly one error and an empty output, for each way the input can be wrong.
struct BadCase
{
  const char* Name;
  vtkSmartPointer<vtkPolyData> Mesh;
  vtkSmartPointer<vtkImageData> Texture;
  void (*Configure)(vtkTxkApplyTexture*);
};

void NoConfiguration(vtkTxkApplyTexture*) {}

TEST(TxkApplyTexture, BadInputGivesOneErrorAndAnEmptyOutput)
{
  auto good = PointsWithUV({ { 0.5, 0.5 }, { 0.25, 0.75 } });
  auto texture = Checker(4);
  auto noTCoords = vtkSmartPointer<vtkPolyData>::New();
  noTCoords->DeepCopy(good);
  noTCoords->GetPointData()->Initialize();
  auto oneComponent = vtkSmartPointer<vtkPolyData>::New();
  oneComponent->DeepCopy(good);
  vtkNew<vtkFloatArray> u;
  u->SetNumberOfTuples(2);
  u->FillValue(0.5f);
  oneComponent->GetPointData()->SetTCoords(u);
  auto badDerivatives = vtkSmartPointer<vtkPolyData>::New();
  badDerivatives->DeepCopy(good);
  vtkNew<vtkFloatArray> d3;
  d3->SetName("dUVdx");
  d3->SetNumberOfComponents(3);
  d3->SetNumberOfTuples(2);
  d3->FillValue(0.0f);
  badDerivatives->GetPointData()->AddArray(d3);
  vtkNew<vtkFloatArray> d2;
  d2->SetName("dUVdy");
  d2->SetNumberOfComponents(2);
  d2->SetNumberOfTuples(2);
  d2->FillValue(0.0f);
  badDerivatives->GetPointData()->AddArray(d2);
  auto shortJacobian = vtkSmartPointer<vtkPolyData>::New();
  shortJacobian->DeepCopy(good);
  vtkNew<vtkFloatArray> j4;
  j4->SetName("TCoordsJacobian");
  j4->SetNumberOfComponents(4);
  j4->SetNumberOfTuples(2);
  j4->FillValue(0.0f);
  shortJacobian->GetPointData()->AddArray(j4);
  auto empty = vtkSmartPointer<vtkPolyData>::New();
  auto shortArray = vtkSmartPointer<vtkPolyData>::New();
  shortArray->DeepCopy(good);
  txktest::AddArrayOfLength(shortArray->GetPointData(), "Short", 1);

  auto volume = ByteImage(2, 2, 1, [](int, int, int) { return 1; });
  volume->SetDimensions(2, 2, 2);
  vtkNew<vtkUnsignedCharArray> eight;
  eight->SetNumberOfTuples(8);
  eight->FillValue(1);
  volume->GetPointData()->SetScalars(eight);
  auto fiveComponents = ByteImage(2, 2, 5, [](int, int, int) { return 1; });
  auto noScalars = vtkSmartPointer<vtkImageData>::New();
  noScalars->SetDimensions(4, 4, 1);
  auto noTexels = vtkSmartPointer<vtkImageData>::New();
  auto nanTexel = FloatImage(2, 2, 3, [](int x, int y, int k) {
    return x == 1 && y == 1 && k == 2 ? std::numeric_limits<double>::quiet_NaN() : 0.5;
  });

  const BadCase cases[] = {
    { "no points", empty, texture, NoConfiguration },
    { "point array of 1 tuple for 2 points", shortArray, texture, NoConfiguration },
    { "no texture coordinates", noTCoords, texture, NoConfiguration },
    { "named texture coordinates missing", good, texture,
      [](vtkTxkApplyTexture* a) { a->SetTCoordsArrayName("Nothing"); } },
    { "1-component texture coordinates", oneComponent, texture, NoConfiguration },
    { "no texture", good, nullptr, NoConfiguration },
    { "3D texture", good, volume, NoConfiguration },
    { "5 components", good, fiveComponents, NoConfiguration },
    { "no scalars", good, noScalars, NoConfiguration },
    { "no texels", good, noTexels, NoConfiguration },
    { "NaN texel", good, nanTexel, NoConfiguration },
    { "missing derivative arrays", good, texture,
      [](vtkTxkApplyTexture* a) { a->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_DERIVATIVE_ARRAYS); } },
    { "3-component derivative array", badDerivatives, texture,
      [](vtkTxkApplyTexture* a) { a->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_DERIVATIVE_ARRAYS); } },
    { "missing Jacobian", good, texture,
      [](vtkTxkApplyTexture* a) {
        a->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_JACOBIAN);
        a->SetSampleSpacing(0.1);
      } },
    { "4-component Jacobian", shortJacobian, texture,
      [](vtkTxkApplyTexture* a) {
        a->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_JACOBIAN);
        a->SetSampleSpacing(0.1);
      } },
    { "Jacobian without a spacing", GridPlane(true), texture,
      [](vtkTxkApplyTexture* a) { a->SetFootprintSource(vtkTxkApplyTexture::FOOTPRINT_JACOBIAN); } },
    { "NaN surface colour (it made every output colour NaN)", good, texture,
      [](vtkTxkApplyTexture* a) {
        a->SetApplicationMode(vtkTxkApplyTexture::MODULATE);
        a->SetSurfaceColor(std::numeric_limits<double>::quiet_NaN(), 0.5, 0.5, 1.0);
      } },
    { "infinite border colour", good, texture,
      [](vtkTxkApplyTexture* a) { a->SetBorderColor(0, 0, std::numeric_limits<double>::infinity(), 1); } },
    { "NaN blend colour", good, texture,
      [](vtkTxkApplyTexture* a) { a->SetBlendColor(0, std::numeric_limits<double>::quiet_NaN(), 0); } },
    { "NaN LodBias", good, texture,
      [](vtkTxkApplyTexture* a) { a->SetLodBias(std::numeric_limits<double>::quiet_NaN()); } },
    { "missing surface colour array", good, texture,
      [](vtkTxkApplyTexture* a) {
        a->SetApplicationMode(vtkTxkApplyTexture::MODULATE);
        a->SetSurfaceColorArrayName("Nothing");
      } },
  };
  for (const BadCase& c : cases)
  {
    TxkMessageCatcher messages;
    vtkNew<vtkTxkApplyTexture> apply;
    apply->SetInputData(c.Mesh);
    if (c.Texture)
    {
      apply->SetTextureData(c.Texture);
    }
    c.Configure(apply);
    apply->Update();
    EXPECT_EQ(messages.Errors().size(), 1u) << c.Name << ":\n" << messages.AllErrors();
    EXPECT_EQ(apply->GetOutput()->GetNumberOfPoints(), 0) << c.Name;
    EXPECT_EQ(Result(apply->GetOutput()), nullptr) << c.Name;
  }
}

// The renderer's two geometry paths agree: a large quad in the plane y = 0 rasterised as a mesh
// (perspective-correct uv and its derivatives) gives the picture the analytic infinite plane gives
// (ray differentials), pixel by pixel, wherever the quad is seen.
TEST(TxkTextureRenderer, MeshAndAnalyticPlaneAgree)
{
  auto texture = ByteImage(64, 64, 3, [](int x, int y, int k) { return ((x / 8 + y / 8) % 2) * 200 + 20 * k; });
  const double tile = 2.0;
  vtkNew<vtkPolyData> quad;
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> uv;
  uv->SetNumberOfComponents(2);
  const double corners[4][2] = { { -40, -40 }, { 40, -40 }, { 40, -0.6 }, { -40, -0.6 } }; // all in front
  for (const auto& c : corners)
  {
    points->InsertNextPoint(c[0], 0.0, c[1]);
    uv->InsertNextTuple2(c[0] / tile, c[1] / tile);
  }
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(4, ids);
  quad->SetPoints(points);
  quad->SetPolys(polys);
  quad->GetPointData()->SetTCoords(uv);

  auto render = [&](int mode) {
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetInputData(quad);
    renderer->SetTextureData(texture);
    renderer->SetGeometryMode(mode);
    renderer->SetOutputSize(96, 64);
    renderer->SetCameraPosition(0.0, 1.0, 0.0);
    renderer->SetCameraFocalPoint(0.0, 1.0 - std::sin(0.3), -std::cos(0.3));
    renderer->SetCameraViewUp(0.0, 1.0, 0.0);
    renderer->SetViewAngle(50.0);
    renderer->SetPlaneTileSize(tile);
    renderer->SetShading(vtkTxkTextureRenderer::NO_SHADING);
    renderer->SetFilterMethod(vtkTxkApplyTexture::EWA);
    renderer->SetOutputEncoding(0);
    renderer->Update();
    vtkSmartPointer<vtkImageData> picture = renderer->GetOutput();
    return picture;
  };
  auto mesh = render(vtkTxkTextureRenderer::MESH);
  auto plane = render(vtkTxkTextureRenderer::INFINITE_PLANE);
  vtkDataArray* a = mesh->GetPointData()->GetScalars();
  vtkDataArray* b = plane->GetPointData()->GetScalars();
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->GetNumberOfTuples(), 96 * 64);
  ASSERT_EQ(a->GetNumberOfComponents(), 4);
  int compared = 0, background = 0;
  for (vtkIdType p = 0; p < a->GetNumberOfTuples(); ++p)
  {
    if (a->GetComponent(p, 3) == 1.0 && std::abs(a->GetComponent(p, 0) - 0.02) < 1e-6 &&
      std::abs(a->GetComponent(p, 1) - 0.02) < 1e-6)
    {
      ++background; // the quad ends before the horizon
      continue;
    }
    ++compared;
    for (int k = 0; k < 4; ++k)
    {
      ASSERT_NEAR(a->GetComponent(p, k), b->GetComponent(p, k), 2e-3) << "pixel " << p << " channel " << k;
    }
  }
  EXPECT_GT(compared, 96 * 20);
  EXPECT_GT(background, 0);
}

TEST(TxkTextureRenderer, BadInputGivesOneErrorAndAnEmptyPicture)
{
  auto texture = Checker(4);
  {
    TxkMessageCatcher messages;
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetGeometryMode(vtkTxkTextureRenderer::INFINITE_PLANE);
    renderer->Update();
    EXPECT_EQ(messages.Errors().size(), 1u) << messages.AllErrors();
    EXPECT_EQ(renderer->GetOutput()->GetNumberOfPoints(), 0);
  }
  {
    TxkMessageCatcher messages;
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetTextureData(texture);
    renderer->SetInputData(PointsWithUV({}));
    renderer->Update();
    EXPECT_EQ(messages.Errors().size(), 1u) << messages.AllErrors();
    EXPECT_EQ(renderer->GetOutput()->GetNumberOfPoints(), 0);
  }
  // A mesh whose quad names a missing point, and one whose texture coordinates are short: the
  // rasterizer read past the end of the points (and crashed) or of the array.
  for (const bool missingPoint : { true, false })
  {
    vtkNew<vtkPolyData> quad;
    vtkNew<vtkPoints> points;
    vtkNew<vtkFloatArray> uv;
    uv->SetNumberOfComponents(2);
    for (int i = 0; i < 4; ++i)
    {
      points->InsertNextPoint(i % 3 == 0 ? -1.0 : 1.0, 0.0, i < 2 ? -2.0 : -1.0);
      uv->InsertNextTuple2(i % 3 == 0 ? 0.0 : 1.0, i < 2 ? 0.0 : 1.0);
    }
    if (!missingPoint)
    {
      uv->SetNumberOfTuples(3);
    }
    const vtkIdType ids[4] = { 0, 1, 2, missingPoint ? 7 : 3 };
    vtkNew<vtkCellArray> polys;
    polys->InsertNextCell(4, ids);
    quad->SetPoints(points);
    quad->SetPolys(polys);
    quad->GetPointData()->SetTCoords(uv);
    TxkMessageCatcher messages;
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetTextureData(texture);
    renderer->SetInputData(quad);
    renderer->Update();
    ASSERT_EQ(messages.Errors().size(), 1u) << messages.AllErrors();
    const char* expected = missingPoint ? "Cell 0 refers to point 7, but the input has 4 points"
                                        : "has 3 tuples for 4 points";
    EXPECT_NE(messages.Errors()[0].find(expected), std::string::npos) << messages.Errors()[0];
    EXPECT_EQ(renderer->GetOutput()->GetNumberOfPoints(), 0);
  }
  {
    TxkMessageCatcher messages;
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetTextureData(texture);
    renderer->SetGeometryMode(vtkTxkTextureRenderer::INFINITE_PLANE);
    renderer->SetCameraFocalPoint(0, 0, 1); // equals the position
    renderer->Update();
    EXPECT_EQ(messages.Errors().size(), 1u) << messages.AllErrors();
    EXPECT_EQ(renderer->GetOutput()->GetNumberOfPoints(), 0);
  }
  // Sizes below 1 x 1 gave a 1 x 1 or 1 x 10 picture; INT_MAX x INT_MAX threw std::length_error
  // out of the filter (the process aborted) and sizes whose buffers cannot be allocated threw
  // std::bad_alloc. Both encodings: 16 bytes a pixel pass size_t sooner than 4.
  const int huge = std::numeric_limits<int>::max();
  struct SizeCase
  {
    int Width, Height;
    const char* Expected;
  };
  const SizeCase sizes[] = { { 0, 0, "both must be at least 1" }, { -7, -7, "both must be at least 1" },
    { -5, 10, "both must be at least 1" }, { 10, 0, "both must be at least 1" },
    { huge, huge, "more pixel values than a vtkIdType counts" },
    { 1 << 30, 1 << 30, "cannot be allocated" } };
  for (const SizeCase& size : sizes)
  {
    for (const int mode : { vtkTxkTextureRenderer::MESH, vtkTxkTextureRenderer::INFINITE_PLANE })
    {
      for (const int encoding : { 0, 1 })
      {
        vtkNew<vtkPlaneSource> plane;
        TxkMessageCatcher messages;
        vtkNew<vtkTxkTextureRenderer> renderer;
        renderer->SetInputConnection(plane->GetOutputPort());
        renderer->SetTextureData(texture);
        renderer->SetGeometryMode(mode);
        renderer->SetCameraPosition(0, 0.5, 3);
        renderer->SetOutputEncoding(encoding);
        renderer->SetOutputSize(size.Width, size.Height);
        renderer->Update();
        ASSERT_EQ(messages.Errors().size(), 1u)
          << size.Width << " x " << size.Height << ":\n" << messages.AllErrors();
        EXPECT_NE(messages.Errors()[0].find(size.Expected), std::string::npos) << messages.Errors()[0];
        EXPECT_EQ(renderer->GetOutput()->GetNumberOfPoints(), 0);
      }
    }
  }
  // The setters let NaN through (their clamps too) and infinity where they do not clamp: a NaN
  // ViewAngle gave only background, a NaN Ambient or SurfaceColor NaN pixels, without an error.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct ParameterCase
  {
    const char* Name;
    std::function<void(vtkTxkTextureRenderer*)> Set;
  };
  const ParameterCase parameters[] = {
    { "CameraPosition", [=](vtkTxkTextureRenderer* r) { r->SetCameraPosition(0, nan, 3); } },
    { "CameraFocalPoint", [=](vtkTxkTextureRenderer* r) { r->SetCameraFocalPoint(inf, 0, 0); } },
    { "CameraViewUp", [=](vtkTxkTextureRenderer* r) { r->SetCameraViewUp(0, nan, 0); } },
    { "ViewAngle", [=](vtkTxkTextureRenderer* r) { r->SetViewAngle(nan); } },
    { "Ambient", [=](vtkTxkTextureRenderer* r) { r->SetAmbient(nan); } },
    { "Background", [=](vtkTxkTextureRenderer* r) { r->SetBackground(0, 0, inf, 1); } },
    { "BorderColor", [=](vtkTxkTextureRenderer* r) { r->SetBorderColor(0, 0, 0, nan); } },
    { "LodBias", [=](vtkTxkTextureRenderer* r) { r->SetLodBias(nan); } },
    { "SurfaceColor", [=](vtkTxkTextureRenderer* r) { r->SetSurfaceColor(nan, nan, nan, 1); } },
    { "BlendColor", [=](vtkTxkTextureRenderer* r) { r->SetBlendColor(0, -inf, 0); } },
  };
  for (const ParameterCase& parameter : parameters)
  {
    vtkNew<vtkPlaneSource> plane;
    TxkMessageCatcher messages;
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetInputConnection(plane->GetOutputPort());
    renderer->SetTextureData(texture);
    renderer->SetCameraPosition(0, 0, 3);
    renderer->SetOutputSize(16, 16);
    renderer->SetOutputEncoding(0);
    parameter.Set(renderer);
    renderer->Update();
    ASSERT_EQ(messages.Errors().size(), 1u) << parameter.Name << ":\n" << messages.AllErrors();
    EXPECT_NE(messages.Errors()[0].find(std::string(parameter.Name) + " ("), std::string::npos)
      << messages.Errors()[0];
    EXPECT_EQ(renderer->GetOutput()->GetNumberOfPoints(), 0) << parameter.Name;
  }
  {
    // Too far apart to subtract: the real reason, not a "degenerate" camera.
    TxkMessageCatcher messages;
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetTextureData(texture);
    renderer->SetGeometryMode(vtkTxkTextureRenderer::INFINITE_PLANE);
    renderer->SetCameraPosition(0, 1, 1e308);
    renderer->SetCameraFocalPoint(0, 0, -1e308);
    renderer->Update();
    ASSERT_EQ(messages.Errors().size(), 1u) << messages.AllErrors();
    EXPECT_NE(messages.Errors()[0].find("too far apart"), std::string::npos) << messages.Errors()[0];
    EXPECT_EQ(renderer->GetOutput()->GetNumberOfPoints(), 0);
  }
}

// The scene scaled by 2^532 (1e160) or 2^1000 (1e301), camera included, is the same picture: the
// camera's squared lengths overflowed and it was refused ("view-up is parallel"), a face normal's
// cross product overflowed, and 1 / depth² vanished in the derivatives.
TEST(TxkTextureRenderer, DistantCameraSeesWhatANearOneSees)
{
  auto texture = ByteImage(32, 32, 3, [](int x, int y, int k) { return ((x / 4 + y / 4) % 2) * 200 + 20 * k; });
  auto render = [&](int exponent, int mode) {
    const double scale = std::ldexp(1.0, exponent);
    vtkNew<vtkPolyData> quad;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkFloatArray> uv;
    uv->SetNumberOfComponents(2);
    const double corners[4][3] = { { -1, -1, -0.3 }, { 1, -1, 0.2 }, { 1, 1, 0.4 }, { -1, 1, -0.1 } };
    for (const auto& c : corners)
    {
      points->InsertNextPoint(scale * c[0], scale * c[1], scale * c[2]);
      uv->InsertNextTuple2(1.5 * (c[0] + 1), 1.5 * (c[1] + 1));
    }
    const vtkIdType ids[4] = { 0, 1, 2, 3 };
    vtkNew<vtkCellArray> polys;
    polys->InsertNextCell(4, ids);
    quad->SetPoints(points);
    quad->SetPolys(polys);
    quad->GetPointData()->SetTCoords(uv);
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetInputData(quad);
    renderer->SetTextureData(texture);
    renderer->SetGeometryMode(mode);
    renderer->SetPlaneTileSize(scale);
    renderer->SetOutputSize(24, 16);
    renderer->SetCameraPosition(0.3 * scale, 1.2 * scale, 2.5 * scale);
    renderer->SetCameraFocalPoint(0.0, 0.0, 0.0);
    renderer->SetShading(vtkTxkTextureRenderer::FLAT);
    renderer->SetFilterMethod(vtkTxkApplyTexture::EWA);
    renderer->SetOutputEncoding(0);
    TxkMessageCatcher messages;
    renderer->Update();
    EXPECT_TRUE(messages.Errors().empty()) << "2^" << exponent << ":\n" << messages.AllErrors();
    vtkSmartPointer<vtkImageData> picture = renderer->GetOutput();
    return picture;
  };
  for (const int mode : { vtkTxkTextureRenderer::MESH, vtkTxkTextureRenderer::INFINITE_PLANE })
  {
    vtkSmartPointer<vtkImageData> near = render(0, mode);
    vtkDataArray* expected = near->GetPointData()->GetScalars();
    ASSERT_NE(expected, nullptr);
    ASSERT_EQ(expected->GetNumberOfTuples(), 24 * 16);
    int lit = 0;
    for (vtkIdType p = 0; p < expected->GetNumberOfTuples(); ++p)
    {
      lit += std::abs(expected->GetComponent(p, 0) - 0.02) > 1e-6; // not background
    }
    EXPECT_GT(lit, 24 * 16 / 4) << "mode " << mode;
    for (const int exponent : { 532, 1000 })
    {
      vtkSmartPointer<vtkImageData> far = render(exponent, mode);
      vtkDataArray* actual = far->GetPointData()->GetScalars();
      ASSERT_NE(actual, nullptr) << "2^" << exponent << ", mode " << mode;
      ASSERT_EQ(actual->GetNumberOfTuples(), expected->GetNumberOfTuples());
      for (vtkIdType p = 0; p < expected->GetNumberOfTuples(); ++p)
      {
        for (int k = 0; k < 4; ++k)
        {
          ASSERT_EQ(actual->GetComponent(p, k), expected->GetComponent(p, k))
            << "2^" << exponent << ", mode " << mode << ", pixel " << p << " channel " << k;
        }
      }
    }
  }
}

// The renderer applies the texel to its surface colour with the texture-environment equations,
// written out here for a constant texture on an unshaded plane.
TEST(TxkTextureRenderer, ApplicationModesCombineTexelAndSurfaceColour)
{
  auto texture = FloatImage(1, 1, 3, [](int, int, int k) { return k == 0 ? 0.2 : (k == 1 ? 0.6 : 0.9); });
  const double ct[3] = { 0.2, 0.6, 0.9 }, cf[3] = { 0.5, 0.4, 0.3 }, cc[3] = { 1.0, 0.0, 0.5 };
  struct Case
  {
    int Mode;
    double Expected[3];
  };
  const Case cases[] = {
    { vtkTxkApplyTexture::APPLY_NONE, { ct[0], ct[1], ct[2] } },
    { vtkTxkApplyTexture::DECAL, { ct[0], ct[1], ct[2] } },
    { vtkTxkApplyTexture::MODULATE, { cf[0] * ct[0], cf[1] * ct[1], cf[2] * ct[2] } },
    { vtkTxkApplyTexture::BLEND,
      { cf[0] * (1 - ct[0]) + cc[0] * ct[0], cf[1] * (1 - ct[1]) + cc[1] * ct[1],
        cf[2] * (1 - ct[2]) + cc[2] * ct[2] } },
    { vtkTxkApplyTexture::ADD,
      { std::min(1.0, cf[0] + ct[0]), std::min(1.0, cf[1] + ct[1]), std::min(1.0, cf[2] + ct[2]) } },
  };
  for (const Case& c : cases)
  {
    vtkNew<vtkTxkTextureRenderer> renderer;
    renderer->SetGeometryMode(vtkTxkTextureRenderer::INFINITE_PLANE);
    renderer->SetTextureData(texture);
    renderer->SetTextureColorSpace(vtkTxkApplyTexture::LINEAR);
    renderer->SetOutputSize(4, 4);
    renderer->SetCameraPosition(0.0, 1.0, 0.0);
    renderer->SetCameraFocalPoint(0.0, 0.0, 0.0);
    renderer->SetCameraViewUp(0.0, 0.0, -1.0);
    renderer->SetShading(vtkTxkTextureRenderer::NO_SHADING);
    renderer->SetFilterMethod(vtkTxkApplyTexture::BILINEAR);
    renderer->SetApplicationMode(c.Mode);
    renderer->SetSurfaceColor(cf[0], cf[1], cf[2], 1.0);
    renderer->SetBlendColor(cc[0], cc[1], cc[2]);
    renderer->SetOutputEncoding(0);
    renderer->Update();
    vtkDataArray* pixels = renderer->GetOutput()->GetPointData()->GetScalars();
    ASSERT_TRUE(pixels);
    ASSERT_EQ(pixels->GetNumberOfTuples(), 16);
    for (vtkIdType p = 0; p < 16; ++p)
    {
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(pixels->GetComponent(p, k), c.Expected[k], 1e-6) << "mode " << c.Mode << " channel " << k;
      }
      EXPECT_EQ(pixels->GetComponent(p, 3), 1.0);
    }
  }
}

} // namespace

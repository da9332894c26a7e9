// TxkRendererBenchmark: frame time and accuracy of a whole picture of scene (a) of
// TxkTextureBenchmark (an infinite 1024² checkerboard, 32-texel squares, one repeat per 2 world
// units, seen from 1 unit above at a pitch of -10° with a 60° field of view), rendered
//  - by vtkTxkTextureRenderer (Texkit's sampler per pixel, vtkSMPTools over the rows: all cores),
//  - by VTK's vtkTexture through a real render window (the OpenGL driver's filtering; on this
//    machine Mesa llvmpipe), nearest, linear and mip-mapped,
// in the same run, both scored against the same reference: vtkTxkTextureRenderer with the Area
// method, the exact box average of each pixel's footprint parallelogram (the "area" reference of
// TxkTextureBenchmark). Both pictures are quantised to 8 bits before scoring (the GL one is read
// back as 8-bit RGB). Only pixels whose top edge meets the plane within GLPlaneHalfSize of the
// camera are scored (the GL plane is that square), i.e. all but a few rows below the horizon.
//
// Needs an X display (the GL rows): xvfb-run -a build/bin/TxkRendererBenchmark --repeat 9
// vtkTexture rows: VTK's default MaximumAnisotropicFiltering (4), and mipmap with 1 (plain GL
// trilinear). The SMP backend is STDThread unless VTK_SMP_BACKEND_IN_USE is set.
// Options: --size N (default 512), --repeat R (timed frames per row, median, default 9),
//   --temp DIR (cached reference, default ./txk-renderer-benchmark), --csv FILE, --gl-plane H
//   (half-size of the GL square and of the scored region, default 100 world units).
// Timings are never asserted; the bench-smoke test only checks that a tiny run works.
#include "TxkBenchmarkScore.h"

#include "vtkTxkApplyTexture.h"
#include "vtkTxkTextureRenderer.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSMPTools.h"
#include "vtkTexture.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr double Pi = 3.14159265358979323846;

// Scene (a).
constexpr int TextureSide = 1024, Square = 32;
constexpr double Height = 1.0, PitchDeg = -10.0, FovDeg = 60.0, Tile = 2.0;
// The GL plane is a square of this half-size around the camera, and only pixels whose top edge
// meets the plane inside it are scored (for every row). Farther out, Mesa llvmpipe's anisotropic
// filtering (vtkTexture's default MaximumAnisotropicFiltering is 4) took seconds per frame: with a
// 200-unit square a 128² frame took 15 s, with 100 units 6 ms (and 1 ms with anisotropy 1).
double GLPlaneHalfSize = 100.0;

struct Options
{
  int Size = 512;
  int Repeat = 9;
  std::string Temp = "txk-renderer-benchmark";
  std::string Csv;
};

vtkSmartPointer<vtkImageData> Checkerboard()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(TextureSide, TextureSide, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* texels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < TextureSide; ++y)
    for (int x = 0; x < TextureSide; ++x)
      texels[y * TextureSide + x] = ((x / Square + y / Square) % 2) ? 255 : 0;
  return image;
}

void CameraOf(double position[3], double focal[3])
{
  const double pitch = PitchDeg * Pi / 180;
  position[0] = 0;
  position[1] = Height;
  position[2] = 0;
  focal[0] = 0;
  focal[1] = Height + std::sin(pitch);
  focal[2] = -std::cos(pitch);
}

// Pixels (row 0 at the bottom) whose top-edge corners see the plane y = 0 inside the GL square.
std::vector<char> ScoredPixels(int n)
{
  const double pitch = PitchDeg * Pi / 180;
  const double step = 2 * std::tan(0.5 * FovDeg * Pi / 180) / n;
  std::vector<char> valid(std::size_t(n) * n, 0);
  for (int row = 0; row < n; ++row)
    for (int column = 0; column < n; ++column)
    {
      bool inside = true;
      for (const double x : { double(column), column + 1.0 })
      {
        // Ray direction: forward (0, sin p, -cos p) + a·right (1, 0, 0) + b·up (0, cos p, sin p).
        const double a = (x - 0.5 * n) * step, b = (row + 1.0 - 0.5 * n) * step;
        const double dy = std::sin(pitch) + b * std::cos(pitch);
        const double dz = -std::cos(pitch) + b * std::sin(pitch);
        const double t = dy < -1e-12 ? -Height / dy : -1.0;
        inside = inside && t > 0 && std::abs(t * a) < GLPlaneHalfSize && std::abs(t * dz) < GLPlaneHalfSize;
      }
      valid[std::size_t(row) * n + column] = inside;
    }
  return valid;
}

// The picture of vtkTxkTextureRenderer with a filter method, as linear floats (grey).
vtkSmartPointer<vtkTxkTextureRenderer> MakeRenderer(vtkImageData* texture, int size, int method)
{
  auto renderer = vtkSmartPointer<vtkTxkTextureRenderer>::New();
  renderer->SetTextureData(texture);
  renderer->SetGeometryMode(vtkTxkTextureRenderer::INFINITE_PLANE);
  renderer->SetPlaneTileSize(Tile);
  renderer->SetOutputSize(size, size);
  double position[3], focal[3];
  CameraOf(position, focal);
  renderer->SetCameraPosition(position);
  renderer->SetCameraFocalPoint(focal);
  renderer->SetCameraViewUp(0, 1, 0);
  renderer->SetViewAngle(FovDeg);
  renderer->SetShading(vtkTxkTextureRenderer::NO_SHADING);
  renderer->SetApplicationMode(vtkTxkApplyTexture::APPLY_NONE);
  renderer->SetTextureColorSpace(vtkTxkApplyTexture::LINEAR); // 0/255 are 0/1, as GL reads them
  renderer->SetOutputEncoding(vtkTxkApplyTexture::LINEAR_FLOAT);
  renderer->SetFilterMethod(method);
  renderer->SetLodRule(vtkTxkApplyTexture::LOD_AXIS_WIDTH_BLEND);
  renderer->SetMaxAnisotropy(16);
  return renderer;
}

std::vector<float> Grey(vtkImageData* picture)
{
  vtkDataArray* rgba = picture->GetPointData()->GetScalars();
  std::vector<float> grey(static_cast<std::size_t>(rgba->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < rgba->GetNumberOfTuples(); ++i)
    grey[i] = static_cast<float>(rgba->GetComponent(i, 0));
  return grey;
}

std::vector<float> Quantised(std::vector<float> v)
{
  for (float& x : v)
    x = std::round(std::clamp(x, 0.0f, 1.0f) * 255.0f) / 255.0f;
  return v;
}

void Score(const std::vector<float>& image, const std::vector<float>& reference,
  const std::vector<char>& valid, double& psnr, double& maxError)
{
  const txkbench::ImageScore score = txkbench::ScoreImage(image, reference, valid, 1);
  psnr = score.Psnr;
  maxError = score.MaxError;
}

double MedianMs(int repeat, const std::function<void()>& frame)
{
  std::vector<double> ms;
  for (int k = 0; k < repeat; ++k)
  {
    const auto t0 = Clock::now();
    frame();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

struct Row
{
  std::string Engine, Method;
  double Ms = 0, Psnr = 0, Max = 0;
};

int Usage(const char* argv0)
{
  std::fprintf(stderr, "usage: %s [--size N] [--repeat R] [--temp DIR] [--csv FILE]\n", argv0);
  return 2;
}
} // namespace

int main(int argc, char** argv)
{
  Options opt;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (i + 1 >= argc)
      return Usage(argv[0]);
    const std::string v = argv[++i];
    if (a == "--size")
      opt.Size = std::max(8, std::atoi(v.c_str()));
    else if (a == "--repeat")
      opt.Repeat = std::max(1, std::atoi(v.c_str()));
    else if (a == "--temp")
      opt.Temp = v;
    else if (a == "--csv")
      opt.Csv = v;
    else if (a == "--gl-plane")
      GLPlaneHalfSize = std::atof(v.c_str());
    else
      return Usage(argv[0]);
  }
  const int n = opt.Size;
  const std::vector<char> valid = ScoredPixels(n);
  // ParaView's VTK defaults to the Sequential SMP backend (no threads); unless
  // VTK_SMP_BACKEND_IN_USE says otherwise, use STDThread so that the renderer runs on all cores.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE") && !vtkSMPTools::SetBackend("STDThread"))
    std::fprintf(stderr, "warning: no STDThread SMP backend; staying on %s\n", vtkSMPTools::GetBackend());
  std::error_code ec;
  fs::create_directories(opt.Temp, ec);
  vtkSmartPointer<vtkImageData> texture = Checkerboard();

  // The reference, cached by size.
  const std::string refFile = (fs::path(opt.Temp) / ("ref-area-" + std::to_string(n) + ".f32")).string();
  std::vector<float> reference(std::size_t(n) * n);
  {
    std::ifstream in(refFile, std::ios::binary);
    in.read(reinterpret_cast<char*>(reference.data()), std::streamsize(reference.size() * sizeof(float)));
    if (!in || std::size_t(in.gcount()) != reference.size() * sizeof(float))
    {
      const auto t0 = Clock::now();
      auto area = MakeRenderer(texture, n, vtkTxkApplyTexture::AREA);
      area->Update();
      reference = Grey(area->GetOutput());
      std::ofstream out(refFile, std::ios::binary);
      out.write(reinterpret_cast<const char*>(reference.data()), std::streamsize(reference.size() * sizeof(float)));
      std::fprintf(stderr, "reference (Area per pixel) in %.1f s\n",
        std::chrono::duration<double>(Clock::now() - t0).count());
    }
  }

  std::vector<Row> rows;
  std::string glRenderer;
  // Texkit: each method's frame is a whole RequestData (rays, footprints, lookups, output array);
  // the pyramid is built once and kept across updates, as a GL driver keeps its mip levels.
  const std::pair<const char*, int> methods[] = { { "trilinear axis-blend", vtkTxkApplyTexture::TRILINEAR },
    { "anisotropic 16", vtkTxkApplyTexture::ANISOTROPIC }, { "ewa 16", vtkTxkApplyTexture::EWA } };
  for (const auto& m : methods)
  {
    auto renderer = MakeRenderer(texture, n, m.second);
    renderer->Update(); // builds the pyramid
    Row r{ "txk", m.first };
    r.Ms = MedianMs(opt.Repeat, [&] {
      renderer->Modified();
      renderer->Update();
    });
    Score(Quantised(Grey(renderer->GetOutput())), reference, valid, r.Psnr, r.Max);
    rows.push_back(r);
  }

  // VTK: a textured square in a render window; lighting off, so the pixel is the texel.
  {
    vtkNew<vtkPoints> points;
    const double h = GLPlaneHalfSize;
    points->InsertNextPoint(-h, 0, h);
    points->InsertNextPoint(h, 0, h);
    points->InsertNextPoint(h, 0, -h);
    points->InsertNextPoint(-h, 0, -h);
    vtkNew<vtkFloatArray> tcoords;
    tcoords->SetNumberOfComponents(2);
    for (vtkIdType i = 0; i < 4; ++i)
    {
      double p[3];
      points->GetPoint(i, p);
      tcoords->InsertNextTuple2(p[0] / Tile, p[2] / Tile); // uv = (x, z) / tile, as the renderer
    }
    vtkNew<vtkCellArray> quads;
    const vtkIdType quad[4] = { 0, 1, 2, 3 };
    quads->InsertNextCell(4, quad);
    vtkNew<vtkPolyData> plane;
    plane->SetPoints(points);
    plane->SetPolys(quads);
    plane->GetPointData()->SetTCoords(tcoords);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(plane);
    vtkNew<vtkTexture> glTexture;
    glTexture->SetInputData(texture);
    glTexture->RepeatOn();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->SetTexture(glTexture);
    actor->GetProperty()->LightingOff();
    actor->GetProperty()->SetColor(1, 1, 1);
    vtkNew<vtkRenderer> ren;
    ren->AddActor(actor);
    ren->SetBackground(0, 0, 0);
    vtkCamera* camera = ren->GetActiveCamera();
    double position[3], focal[3];
    CameraOf(position, focal);
    camera->SetPosition(position);
    camera->SetFocalPoint(focal);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(FovDeg);
    camera->SetClippingRange(0.01, 4 * GLPlaneHalfSize);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(n, n);
    window->SetMultiSamples(0);
    window->AddRenderer(ren);
    const struct
    {
      const char* Name;
      bool Interpolate, Mipmap;
      float Anisotropy;
    } modes[] = { { "vtkTexture nearest", false, false, 4.0f },
      { "vtkTexture linear", true, false, 4.0f }, { "vtkTexture mipmap", true, true, 4.0f },
      { "vtkTexture mipmap aniso 1", true, true, 1.0f } };
    for (const auto& mode : modes)
    {
      glTexture->SetInterpolate(mode.Interpolate);
      glTexture->SetMipmap(mode.Mipmap);
      glTexture->SetMaximumAnisotropicFiltering(mode.Anisotropy);
      glTexture->Modified();
      window->Render(); // uploads the texture (and builds the driver's mip levels)
      window->WaitForCompletion();
      Row r{ "vtk", mode.Name };
      r.Ms = MedianMs(opt.Repeat, [&] {
        window->Render();
        window->WaitForCompletion();
      });
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      grab->SetInputBufferTypeToRGB();
      grab->ReadFrontBufferOff();
      grab->Update();
      vtkDataArray* rgb = grab->GetOutput()->GetPointData()->GetScalars();
      std::vector<float> picture(std::size_t(n) * n);
      for (vtkIdType i = 0; i < rgb->GetNumberOfTuples() && i < vtkIdType(picture.size()); ++i)
        picture[i] = static_cast<float>(rgb->GetComponent(i, 0) / 255.0);
      Score(picture, reference, valid, r.Psnr, r.Max);
      rows.push_back(r);
    }
    const std::string capabilities = window->ReportCapabilities() ? window->ReportCapabilities() : "";
    const std::size_t at = capabilities.find("OpenGL renderer string:");
    glRenderer = at == std::string::npos ? "unknown"
                                         : capabilities.substr(at + 24, capabilities.find('\n', at) - at - 24);
  }

  std::size_t scored = 0;
  for (char v : valid)
    scored += v ? 1 : 0;
  std::printf("TxkRendererBenchmark (%d px², scene a, %zu scored pixels, %d frames per row, median; "
              "Texkit on %d %s threads; GL renderer %s)\n",
    n, scored, opt.Repeat, vtkSMPTools::GetEstimatedNumberOfThreads(), vtkSMPTools::GetBackend(),
    glRenderer.c_str());
  std::printf("%-5s %-22s %10s %9s %8s\n", "lib", "method", "ms/frame", "dB area", "max");
  for (const Row& r : rows)
    std::printf("%-5s %-22s %10.1f %9.2f %8.4f\n", r.Engine.c_str(), r.Method.c_str(), r.Ms, r.Psnr, r.Max);
  const Row* gl = nullptr;
  for (const Row& r : rows)
    if (r.Method == "vtkTexture mipmap")
      gl = &r;
  for (const Row& r : rows)
    if (r.Engine == "txk" && gl)
      std::printf("  txk %-20s vs vtkTexture mipmap: %5.2fx the frame rate, %+6.2f dB (%s)\n",
        r.Method.c_str(), gl->Ms / r.Ms, r.Psnr - gl->Psnr,
        r.Ms < gl->Ms && r.Psnr > gl->Psnr ? "beats it" : "does not beat it");
  if (!opt.Csv.empty())
  {
    std::ofstream csv(opt.Csv);
    csv << "engine,method,ms_per_frame,psnr_area,max_error_area,size\n";
    for (const Row& r : rows)
      csv << r.Engine << ",\"" << r.Method << "\"," << r.Ms << "," << r.Psnr << "," << r.Max << "," << n << "\n";
  }
  return 0;
}

// Texkit's 3D texture sampling and 3D pyramids against VTK and OpenVDB, side by side in one run.
//
// Scenes (index space = world space, voxel size 1, voxel centres on integers):
//   dense  a size^3 float grid (default 256^3) of a smooth pattern plus a hash, every voxel set;
//   shell  a narrow-band level set of a sphere (openvdb::tools::createLevelSetSphere, radius
//          0.4*size, half-width 3 voxels), as OpenVDB stores it (only the band's leaf nodes).
// Lookup orders:
//   random    uniform points in the grid (dense) or in the band, |distance| < 2 voxels (shell);
//   coherent  scanlines: rows along x, 0.5 voxel apart (dense); rings round the sphere at 0.5
//             voxel steps, slowly weaving through the band (shell).
// Methods, each timed on one thread and on all cores (one sampler/accessor per thread):
//   plain loop         a contiguous float array and an inline trilinear loop: the practical limit;
//   texkit dense       txk::DenseVolume::Accessor + txk::SampleTrilinear (no copy of the voxels);
//   texkit sparse      txk::SparseVolume::Accessor + txk::SampleTrilinear (8^3 bricks, a flat table);
//   vtkImageInterpolator  linear, Interpolate(point, value) per lookup;
//   vtkProbeFilter     the whole filter on a point cloud (vtkSMPTools STDThread for all cores);
//   openvdb box        openvdb::tools::GridSampler<FloatGrid::ConstAccessor, BoxSampler>::isSample.
// VTK's methods and the plain loop sample the shell through its dense bounding box (what VTK needs);
// their memory is reported. Every method's largest difference from the reference (plain loop on
// dense, OpenVDB on the shell) is printed beside its speed.
// Pyramids: txk::VolumePyramid (BuildLevel(all)) against openvdb::tools::MultiResGrid with the same
// number of levels, on both scenes, time and memory of levels >= 1 (each on one thread and on all
// cores; Texkit's threaded build is checked bit-identical to its one-thread build); then a lazy build: a MipTrilinear query set confined to a 16^3 region at a
// footprint of 4 voxels, which builds only the bricks it touches.
//
//   TxkVolumeBenchmark [--size 256] [--lookups 4000000] [--repeat 3] [--threads N] [--csv file]
//                      [--no-probe] [--no-pyramid]
// Times are the best of --repeat runs. The targets are checked at the end.
#include "txk/DenseVolume.h"
#include "txk/SparseVolume.h"
#include "txk/VolumeFootprint.h"
#include "txk/VolumeMipSampler.h"
#include "txk/VolumePyramid.h"
#include "txk/VolumeSampler.h"

#include <vtkDataArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkImageInterpolator.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProbeFilter.h>
#include <vtkSMPTools.h>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/Interpolation.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/MultiResGrid.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#ifndef TXK_BENCHMARK_BUILD_TYPE
#define TXK_BENCHMARK_BUILD_TYPE "unknown"
#endif

namespace
{

struct Options
{
  int Size = 256;
  std::size_t Lookups = 4000000;
  int Repeat = 3;
  int Threads = std::max(1u, std::thread::hardware_concurrency());
  std::string Csv;
  bool Probe = true;
  bool Pyramid = true;
};

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double>(b - a).count();
}

// Runs work(begin, end) over [0, n) on `threads` threads; the best wall time of `repeat` runs.
double TimeParallel(int threads, std::size_t n, int repeat,
  const std::function<void(std::size_t, std::size_t)>& work)
{
  double best = 1e300;
  for (int r = 0; r < repeat; ++r)
  {
    const auto start = Clock::now();
    if (threads <= 1)
    {
      work(0, n);
    }
    else
    {
      std::vector<std::thread> pool;
      for (int t = 0; t < threads; ++t)
      {
        const std::size_t begin = n * t / threads, end = n * (t + 1) / threads;
        pool.emplace_back([&work, begin, end]() { work(begin, end); });
      }
      for (auto& thread : pool)
      {
        thread.join();
      }
    }
    best = std::min(best, Seconds(start, Clock::now()));
  }
  return best;
}

// A float grid in VTK's order (x fastest), and its dimensions.
struct Grid
{
  std::vector<float> Values;
  int Dims[3] = { 0, 0, 0 };
  std::size_t Index(int i, int j, int k) const
  {
    return (static_cast<std::size_t>(k) * Dims[1] + j) * Dims[0] + i;
  }
};

// The practical limit: trilinear on a contiguous array, coordinates clamped to the grid.
inline float PlainTrilinear(const Grid& g, double x, double y, double z)
{
  const auto split = [](double v, int n, int* i, float* t) {
    v = v < 0.0 ? 0.0 : (v > n - 1 ? n - 1 : v);
    int f = static_cast<int>(v);
    f = f > n - 2 ? n - 2 : f;
    *i = f;
    *t = static_cast<float>(v - f);
  };
  int i, j, k;
  float tx, ty, tz;
  split(x, g.Dims[0], &i, &tx);
  split(y, g.Dims[1], &j, &ty);
  split(z, g.Dims[2], &k, &tz);
  const std::size_t sy = g.Dims[0], sz = static_cast<std::size_t>(g.Dims[0]) * g.Dims[1];
  const float* p = g.Values.data() + g.Index(i, j, k);
  const float c00 = p[0] + tx * (p[1] - p[0]);
  const float c10 = p[sy] + tx * (p[sy + 1] - p[sy]);
  const float c01 = p[sz] + tx * (p[sz + 1] - p[sz]);
  const float c11 = p[sz + sy] + tx * (p[sz + sy + 1] - p[sz + sy]);
  const float c0 = c00 + ty * (c10 - c00);
  const float c1 = c01 + ty * (c11 - c01);
  return c0 + tz * (c1 - c0);
}

struct Row
{
  std::string Section, Scene, Order, Method;
  int Threads = 1;
  std::size_t Count = 0;
  double Seconds = 0.0;
  double Rate = 0.0; // lookups/s
  double MaxError = 0.0;
  std::size_t Bytes = 0;
  std::size_t Mismatches = 0; // lookups that differ from the reference by more than 1e-4
};

std::vector<Row> Rows;
bool PyramidMismatch = false; // a threaded pyramid build differed from the one-thread build

void Report(const Row& row)
{
  Rows.push_back(row);
  std::printf("  %-9s %-22s %2d thr  %8.2f M lookups/s  max err %.2e (%zu > 1e-4)  %7.1f MB\n",
    row.Order.c_str(), row.Method.c_str(), row.Threads, row.Rate / 1e6, row.MaxError, row.Mismatches,
    row.Bytes / 1048576.0);
  std::fflush(stdout);
}

std::size_t CountDifferences(const std::vector<float>& a, const std::vector<float>& b, double tolerance)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    count += !(std::abs(static_cast<double>(a[i]) - b[i]) <= tolerance);
  return count;
}

double MaxDifference(const std::vector<float>& a, const std::vector<float>& b)
{
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const double d = std::abs(static_cast<double>(a[i]) - b[i]);
    worst = std::isnan(d) ? 1e300 : std::max(worst, d);
  }
  return worst;
}

// Everything needed to sample one scene with every method.
struct Scene
{
  std::string Name;
  Grid DenseForm;                                  // the dense (bounding-box) form
  openvdb::Coord IndexOrigin{ 0 };                 // index of DenseForm's voxel (0,0,0) in the VDB grid
  openvdb::FloatGrid::Ptr Vdb;                     // OpenVDB's form
  std::shared_ptr<const txk::DenseVolume> TxkDense;
  std::shared_ptr<const txk::SparseVolume> TxkSparse;
  vtkSmartPointer<vtkImageData> Image;             // DenseForm as VTK image data (shared memory)
  std::size_t VdbBytes = 0;
};

vtkSmartPointer<vtkImageData> ImageOf(Grid& grid)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(grid.Dims);
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  values->SetArray(grid.Values.data(), static_cast<vtkIdType>(grid.Values.size()), 1);
  image->GetPointData()->SetScalars(values);
  return image;
}

Scene MakeDense(int size)
{
  Scene scene;
  scene.Name = "dense";
  Grid& g = scene.DenseForm;
  g.Dims[0] = g.Dims[1] = g.Dims[2] = size;
  g.Values.resize(static_cast<std::size_t>(size) * size * size);
  for (int k = 0; k < size; ++k)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i)
      {
        const unsigned h = (static_cast<unsigned>(i) * 73856093u) ^ (static_cast<unsigned>(j) * 19349663u) ^
          (static_cast<unsigned>(k) * 83492791u);
        g.Values[g.Index(i, j, k)] = 1.0f + std::sin(0.05f * i) * std::cos(0.07f * j) + 0.01f * k +
          static_cast<float>(h % 1000) * 1e-4f;
      }
  const openvdb::CoordBBox box(openvdb::Coord(0), openvdb::Coord(size - 1));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(box, g.Values.data());
  scene.Vdb = openvdb::FloatGrid::create(0.0f);
  openvdb::tools::copyFromDense(dense, scene.Vdb->tree(), 0.0f);
  scene.VdbBytes = scene.Vdb->tree().memUsage();
  scene.TxkDense = std::make_shared<txk::DenseVolume>(
    txk::DenseVolume::View(g.Values.data(), { size, size, size }, 1, {}, nullptr));
  const float background = 0.0f;
  scene.TxkSparse = std::make_shared<txk::SparseVolume>(
    txk::SparseVolume::FromDense(*scene.TxkDense, &background, 0.0f));
  scene.Image = ImageOf(g);
  return scene;
}

Scene MakeShell(int size)
{
  Scene scene;
  scene.Name = "shell";
  const float radius = 0.4f * size;
  const float centre = 0.5f * size;
  scene.Vdb = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
    radius, openvdb::Vec3f(centre), 1.0f, 3.0f);
  scene.VdbBytes = scene.Vdb->tree().memUsage();
  openvdb::Coord low(std::numeric_limits<int>::max()), high(std::numeric_limits<int>::min());
  for (auto leaf = scene.Vdb->tree().cbeginLeaf(); leaf; ++leaf)
  {
    low.minComponent(leaf->origin());
    high.maxComponent(leaf->origin().offsetBy(7));
  }
  scene.IndexOrigin = low;
  const glm::ivec3 dims(high.x() - low.x() + 1, high.y() - low.y() + 1, high.z() - low.z() + 1);
  Grid& g = scene.DenseForm;
  g.Dims[0] = dims.x;
  g.Dims[1] = dims.y;
  g.Dims[2] = dims.z;
  g.Values.resize(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(openvdb::CoordBBox(low, high), g.Values.data());
  openvdb::tools::copyToDense(*scene.Vdb, dense);
  const float background = scene.Vdb->background();
  txk::VolumeGeometry geometry;
  geometry.Origin = glm::dvec3(low.x(), low.y(), low.z());
  auto sparse = std::make_shared<txk::SparseVolume>(dims, 1, &background, geometry);
  for (auto leaf = scene.Vdb->tree().cbeginLeaf(); leaf; ++leaf)
  {
    const openvdb::Coord o = leaf->origin() - low;
    float* brick = sparse->ActivateBrick({ o.x() / 8, o.y() / 8, o.z() / 8 });
    for (int z = 0; z < 8; ++z)
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
          brick[x + 8 * y + 64 * z] = leaf->getValue((x << 6) | (y << 3) | z); // leaves are z-fastest
  }
  // Inactive tiles keep their own value (a level set's inside is -background), as OpenVDB reads them.
  const glm::ivec3 bricks = sparse->BrickGridDims();
  auto tile = scene.Vdb->tree().cbeginValueOff();
  tile.setMaxDepth(openvdb::FloatTree::ValueOffCIter::LEAF_DEPTH - 1); // tiles, not leaf voxels
  for (; tile; ++tile)
  {
    const float value = tile.getValue();
    if (value == background)
      continue;
    openvdb::CoordBBox box;
    tile.getBoundingBox(box);
    // Bricks of the tile inside the domain (floor division: tiles below `low` have negative bricks).
    const auto brickOf = [&](const openvdb::Coord& c) {
      const openvdb::Coord d = c - low;
      return glm::ivec3(d.x() >> 3, d.y() >> 3, d.z() >> 3);
    };
    const glm::ivec3 lo = glm::max(brickOf(box.min()), glm::ivec3(0));
    const glm::ivec3 hi = glm::min(brickOf(box.max()), bricks - 1);
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x)
          sparse->SetTile({ x, y, z }, &value);
  }
  scene.TxkSparse = sparse;
  scene.TxkDense = std::make_shared<txk::DenseVolume>(
    txk::DenseVolume::View(g.Values.data(), dims, 1, geometry, nullptr));
  scene.Image = ImageOf(g);
  return scene;
}

// Query points in the dense form's index space.
std::vector<glm::dvec3> RandomPoints(const Scene& scene, std::size_t n, bool shell, int size)
{
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<glm::dvec3> points(n);
  const Grid& g = scene.DenseForm;
  for (auto& p : points)
  {
    if (!shell)
    {
      p = glm::dvec3(unit(rng) * (g.Dims[0] - 1), unit(rng) * (g.Dims[1] - 1), unit(rng) * (g.Dims[2] - 1));
      continue;
    }
    const double z = 2.0 * unit(rng) - 1.0, phi = 2.0 * M_PI * unit(rng);
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double r = 0.4 * size + (4.0 * unit(rng) - 2.0);
    p = glm::dvec3(0.5 * size + r * s * std::cos(phi), 0.5 * size + r * s * std::sin(phi), 0.5 * size + r * z) -
      glm::dvec3(scene.IndexOrigin.x(), scene.IndexOrigin.y(), scene.IndexOrigin.z());
  }
  return points;
}

std::vector<glm::dvec3> CoherentPoints(const Scene& scene, std::size_t n, bool shell, int size)
{
  std::vector<glm::dvec3> points;
  points.reserve(n);
  const Grid& g = scene.DenseForm;
  if (!shell)
  {
    for (std::size_t row = 0; points.size() < n; ++row)
    {
      const double y = 0.3 + static_cast<double>((row * 7) % (g.Dims[1] - 1));
      const double z = 0.7 + static_cast<double>((row / (g.Dims[1] - 1) * 3 + row) % (g.Dims[2] - 1));
      for (double x = 0.25; x < g.Dims[0] - 1 && points.size() < n; x += 0.5)
      {
        points.emplace_back(x, y, z);
      }
    }
    return points;
  }
  const double radius = 0.4 * size;
  const glm::dvec3 shift(scene.IndexOrigin.x(), scene.IndexOrigin.y(), scene.IndexOrigin.z());
  const int rings = static_cast<int>(M_PI * radius / 0.5);
  for (std::size_t pass = 0; points.size() < n; ++pass)
  {
    for (int ring = 0; ring < rings && points.size() < n; ++ring)
    {
      const double theta = M_PI * (ring + 0.5 + 0.37 * pass) / rings;
      const int steps = std::max(1, static_cast<int>(2.0 * M_PI * radius * std::sin(theta) / 0.5));
      for (int s = 0; s < steps && points.size() < n; ++s)
      {
        const double phi = 2.0 * M_PI * s / steps;
        const double r = radius + 1.9 * std::sin(0.02 * s + 0.7 * ring + pass);
        points.push_back(glm::dvec3(0.5 * size + r * std::sin(theta) * std::cos(phi),
                           0.5 * size + r * std::sin(theta) * std::sin(phi), 0.5 * size + r * std::cos(theta)) -
          shift);
      }
    }
  }
  return points;
}

void RunLookups(const Options& options, Scene& scene, const std::string& order,
  const std::vector<glm::dvec3>& points)
{
  const std::size_t n = points.size();
  const bool shell = scene.Name == "shell";
  const glm::dvec3 vdbShift(scene.IndexOrigin.x(), scene.IndexOrigin.y(), scene.IndexOrigin.z());
  const std::size_t denseBytes = scene.DenseForm.Values.size() * sizeof(float);

  // Each method fills out[begin, end) from points[begin, end) with its own sampler or accessor.
  using Work = std::function<void(std::size_t, std::size_t, std::vector<float>&)>;
  struct Method
  {
    std::string Name;
    std::size_t Bytes;
    Work Fill;
  };
  std::vector<Method> methods;
  methods.push_back({ "plain loop", denseBytes, [&](std::size_t b, std::size_t e, std::vector<float>& o) {
                       for (std::size_t i = b; i < e; ++i)
                         o[i] = PlainTrilinear(scene.DenseForm, points[i].x, points[i].y, points[i].z);
                     } });
  methods.push_back({ "texkit dense", scene.TxkDense->MemoryBytes() ? scene.TxkDense->MemoryBytes() : denseBytes,
    [&](std::size_t b, std::size_t e, std::vector<float>& o) {
      txk::DenseVolume::Accessor accessor(*scene.TxkDense);
      const txk::VolumeSampleOptions sampleOptions;
      for (std::size_t i = b; i < e; ++i)
        txk::SampleTrilinear(accessor, sampleOptions, points[i], &o[i]);
    } });
  methods.push_back({ "texkit sparse", scene.TxkSparse->MemoryBytes(),
    [&](std::size_t b, std::size_t e, std::vector<float>& o) {
      txk::SparseVolume::Accessor accessor(*scene.TxkSparse);
      const txk::VolumeSampleOptions sampleOptions;
      for (std::size_t i = b; i < e; ++i)
        txk::SampleTrilinear(accessor, sampleOptions, points[i], &o[i]);
    } });
  methods.push_back({ "openvdb box", scene.VdbBytes, [&](std::size_t b, std::size_t e, std::vector<float>& o) {
                       openvdb::FloatGrid::ConstAccessor accessor = scene.Vdb->getConstAccessor();
                       openvdb::tools::GridSampler<openvdb::FloatGrid::ConstAccessor, openvdb::tools::BoxSampler>
                         sampler(accessor, scene.Vdb->transform());
                       for (std::size_t i = b; i < e; ++i)
                       {
                         const glm::dvec3 p = points[i] + vdbShift;
                         o[i] = sampler.isSample(openvdb::Vec3d(p.x, p.y, p.z));
                       }
                     } });
  methods.push_back({ "vtkImageInterpolator", denseBytes, [&](std::size_t b, std::size_t e, std::vector<float>& o) {
                       vtkNew<vtkImageInterpolator> interpolator;
                       interpolator->SetInterpolationModeToLinear();
                       interpolator->SetBorderModeToClamp();
                       interpolator->Initialize(scene.Image);
                       interpolator->Update();
                       for (std::size_t i = b; i < e; ++i)
                       {
                         double value = 0.0;
                         const double p[3] = { points[i].x, points[i].y, points[i].z };
                         interpolator->Interpolate(p, &value);
                         o[i] = static_cast<float>(value);
                       }
                     } });

  // vtkProbeFilter runs as a whole filter over a point cloud, threaded by vtkSMPTools itself.
  vtkNew<vtkPolyData> cloud;
  if (options.Probe)
  {
    vtkNew<vtkPoints> cloudPoints;
    cloudPoints->SetDataTypeToDouble();
    cloudPoints->SetNumberOfPoints(static_cast<vtkIdType>(n));
    for (std::size_t i = 0; i < n; ++i)
      cloudPoints->SetPoint(static_cast<vtkIdType>(i), points[i].x, points[i].y, points[i].z);
    cloud->SetPoints(cloudPoints);
  }
  const auto probe = [&](int threads, std::vector<float>& o) {
    double seconds = 0.0;
    vtkSMPTools::Config config{ threads, "STDThread", false };
    vtkSMPTools::LocalScope(config, [&]() {
      vtkNew<vtkProbeFilter> filter;
      filter->SetInputData(cloud);
      filter->SetSourceData(scene.Image);
      const auto start = Clock::now();
      filter->Update();
      seconds = Seconds(start, Clock::now());
      vtkDataArray* values = filter->GetOutput()->GetPointData()->GetArray("values");
      for (std::size_t i = 0; i < n; ++i)
        o[i] = values ? static_cast<float>(values->GetComponent(static_cast<vtkIdType>(i), 0)) : NAN;
    });
    return seconds;
  };

  // The reference: the plain loop on dense grids, OpenVDB on the shell (its native form).
  std::vector<float> reference(n);
  methods[shell ? 3 : 0].Fill(0, n, reference);

  // Round-robin over the methods, best of the repeats: on a shared machine, a burst of load then
  // hits every method alike instead of whichever happened to be running.
  const std::size_t count = methods.size() + (options.Probe ? 1 : 0);
  for (int threads : { 1, options.Threads })
  {
    std::vector<double> best(count, 1e300);
    std::vector<std::vector<float>> outputs(count, std::vector<float>(n));
    for (int r = 0; r < options.Repeat; ++r)
    {
      for (std::size_t m = 0; m < count; ++m)
      {
        const double seconds = m < methods.size()
          ? TimeParallel(threads, n, 1,
              [&](std::size_t b, std::size_t e) { methods[m].Fill(b, e, outputs[m]); })
          : probe(threads, outputs[m]);
        best[m] = std::min(best[m], seconds);
      }
    }
    for (std::size_t m = 0; m < count; ++m)
    {
      Row row{ "lookup", scene.Name, order, m < methods.size() ? methods[m].Name : "vtkProbeFilter", threads, n,
        best[m], n / best[m], MaxDifference(reference, outputs[m]), m < methods.size() ? methods[m].Bytes : denseBytes };
      row.Mismatches = CountDifferences(reference, outputs[m], 1e-4);
      Report(row);
    }
  }
}

// Pyramid build time and memory: Texkit's against MultiResGrid at the same number of levels.
void RunPyramids(const Options& options, Scene& scene)
{
  const glm::ivec3 dims(scene.DenseForm.Dims[0], scene.DenseForm.Dims[1], scene.DenseForm.Dims[2]);
  const int levels = txk::VolumeMipLevelCount(dims);
  const bool shell = scene.Name == "shell";
  std::printf("\n%s pyramid, %d levels over %d x %d x %d:\n", scene.Name.c_str(), levels, dims.x, dims.y, dims.z);
  // Round-robin again: Texkit on one thread and on all cores, MultiResGrid on all cores and on one
  // TBB thread. Texkit's builds must be bit-identical whatever the thread count (checked here too).
  double buildBest[4] = { 1e300, 1e300, 1e300, 1e300 };
  std::size_t buildBytes[4] = { 0, 0, 0, 0 };
  bool identical = true;
  for (int r = 0; r < options.Repeat; ++r)
  {
    std::unique_ptr<txk::VolumePyramid> built[2];
    for (int v = 0; v < 2; ++v)
    {
      const auto start = Clock::now();
      built[v] = shell ? std::make_unique<txk::VolumePyramid>(scene.TxkSparse)
                       : std::make_unique<txk::VolumePyramid>(scene.TxkDense);
      built[v]->BuildLevel(built[v]->NumberOfLevels() - 1, v == 0 ? 1 : options.Threads);
      buildBest[v] = std::min(buildBest[v], Seconds(start, Clock::now()));
      buildBytes[v] = built[v]->BuiltBytes();
    }
    if (r == 0)
    {
      for (int k = 1; k < built[0]->NumberOfLevels() && identical; ++k)
      {
        txk::VolumePyramid::Accessor a(*built[0], k), b(*built[1], k);
        const glm::ivec3 d = a.Dims();
        for (int z = 0; z < d.z && identical; ++z)
          for (int y = 0; y < d.y && identical; ++y)
            for (int x = 0; x < d.x && identical; ++x)
              identical = std::memcmp(a.Voxel(x, y, z), b.Voxel(x, y, z), sizeof(float)) == 0;
      }
    }
    for (int v = 2; v <= 3; ++v)
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, v == 2 ? options.Threads : 1);
      const auto start = Clock::now();
      openvdb::tools::MultiResGrid<openvdb::FloatTree> multires(levels, *scene.Vdb);
      buildBest[v] = std::min(buildBest[v], Seconds(start, Clock::now()));
      buildBytes[v] = 0;
      for (std::size_t k = 1; k < multires.numLevels(); ++k)
        buildBytes[v] += multires.constTree(k).memUsage();
    }
  }
  for (int v = 0; v < 4; ++v)
  {
    const int threads = (v == 0 || v == 3) ? 1 : options.Threads;
    const std::string method = v < 2 ? std::string("texkit ") + (shell ? "sparse" : "dense") : "openvdb MultiResGrid";
    Row row{ "pyramid", scene.Name, "build", method, threads, 0, buildBest[v], 0.0, 0.0, buildBytes[v] };
    Rows.push_back(row);
    std::printf("  %-28s %2d thr %8.4f s  %8.1f MB (levels >= 1)\n", row.Method.c_str(), threads, buildBest[v],
      buildBytes[v] / 1048576.0);
  }
  std::printf("  texkit 1-thread and %d-thread pyramids bit-identical: %s\n", options.Threads, identical ? "yes" : "NO");
  if (!identical)
    PyramidMismatch = true;
  if (shell)
  {
    return;
  }
  // Lazy: a query set confined to a 16^3 region, footprint 4 voxels, builds only what it touches.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coordinate(100.0, 116.0);
  std::vector<glm::dvec3> queries(20000);
  for (auto& q : queries)
    q = glm::dvec3(coordinate(rng), coordinate(rng), coordinate(rng));
  double best = 1e300;
  std::size_t built = 0, total = 0, bytes = 0;
  for (int r = 0; r < options.Repeat; ++r)
  {
    const auto start = Clock::now();
    txk::VolumePyramid pyramid(scene.TxkDense);
    txk::VolumeMipSampler sampler(pyramid);
    txk::VolumeSampleOptions sampleOptions;
    sampleOptions.Method = txk::VolumeFilter::MipTrilinear;
    float sink = 0.0f, v = 0.0f;
    for (const auto& q : queries)
    {
      sampler.Sample(sampleOptions, q, 4.0, &v);
      sink += v;
    }
    best = std::min(best, Seconds(start, Clock::now()));
    built = total = 0;
    for (int k = 1; k < pyramid.NumberOfLevels(); ++k)
    {
      const txk::VolumeLevelStats stats = pyramid.LevelStats(k);
      built += stats.BricksBuilt;
      total += static_cast<std::size_t>(stats.BrickGrid.x) * stats.BrickGrid.y * stats.BrickGrid.z;
    }
    bytes = pyramid.BuiltBytes();
    if (!std::isfinite(sink))
      std::printf("  (non-finite lazy result)\n");
  }
  Row row{ "pyramid", scene.Name, "lazy 16^3", "texkit lazy (20k lookups)", 1, queries.size(), best,
    queries.size() / best, static_cast<double>(built), bytes };
  Rows.push_back(row);
  std::printf("  %-34s %8.4f s  %8.3f MB, %zu of %zu bricks of levels >= 1 built\n", row.Method.c_str(), best,
    bytes / 1048576.0, built, total);
}

const Row* Find(const std::string& section, const std::string& scene, const std::string& order,
  const std::string& method, int threads)
{
  for (const Row& row : Rows)
    if (row.Section == section && row.Scene == scene && row.Order == order && row.Method == method &&
      row.Threads == threads)
      return &row;
  return nullptr;
}

// Trilinear is trilinear: on the dense grid every method must agree with the plain loop.
bool CheckAccuracy()
{
  bool ok = true;
  for (const Row& row : Rows)
  {
    if (row.Section == "lookup" && row.Scene == "dense" && !(row.MaxError <= 1e-5))
    {
      std::printf("ACCURACY CHECK FAILED: %s %s (%d thr) differs from the plain loop by %g\n",
        row.Order.c_str(), row.Method.c_str(), row.Threads, row.MaxError);
      ok = false;
    }
  }
  return ok;
}

void CheckTargets(const Options& options)
{
  std::printf("\nTargets (issue 5):\n");
  for (int threads : { 1, options.Threads })
    for (const char* order : { "random", "coherent" })
    {
      const Row* plain = Find("lookup", "dense", order, "plain loop", threads);
      const Row* texkit = Find("lookup", "dense", order, "texkit dense", threads);
      if (plain && texkit)
        std::printf("  dense %-8s %d thr: plain loop / texkit dense = %.2fx (target <= 1.5x): %s\n", order, threads,
          plain->Rate / texkit->Rate, plain->Rate / texkit->Rate <= 1.5 ? "met" : "NOT met");
      const Row* vdb = Find("lookup", "shell", order, "openvdb box", threads);
      const Row* sparse = Find("lookup", "shell", order, "texkit sparse", threads);
      if (vdb && sparse)
        std::printf("  shell %-8s %d thr: texkit sparse / openvdb = %.2fx (target >= 1.5x): %s\n", order, threads,
          sparse->Rate / vdb->Rate, sparse->Rate / vdb->Rate >= 1.5 ? "met" : "NOT met");
    }
  for (const char* scene : { "dense", "shell" })
  {
    for (int threads : { 1, options.Threads })
    {
      const Row* texkit = Find("pyramid", scene, "build", std::string("texkit ") + (std::string(scene) == "shell" ? "sparse" : "dense"), threads);
      const Row* vdb = Find("pyramid", scene, "build", "openvdb MultiResGrid", threads);
      if (texkit && vdb)
        std::printf("  %s pyramid: MultiResGrid / texkit, both %d thr = %.2fx (target >= 2x): %s\n", scene,
          threads, vdb->Seconds / texkit->Seconds, vdb->Seconds / texkit->Seconds >= 2.0 ? "met" : "NOT met");
    }
  }
}

void WriteCsv(const std::string& path)
{
  std::ofstream csv(path);
  csv << "section,scene,order,method,threads,count,seconds,per_second,max_abs_error_or_bricks,mismatches,bytes\n";
  for (const Row& r : Rows)
    csv << r.Section << "," << r.Scene << "," << r.Order << "," << r.Method << "," << r.Threads << "," << r.Count
        << "," << r.Seconds << "," << r.Rate << "," << r.MaxError << "," << r.Mismatches << "," << r.Bytes << "\n";
  std::printf("\nwrote %s\n", path.c_str());
}

} // namespace

int main(int argc, char** argv)
{
  Options options;
  for (int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    const auto next = [&]() -> const char* {
      if (a + 1 >= argc)
      {
        std::fprintf(stderr, "%s needs a value\n", arg.c_str());
        std::exit(2);
      }
      return argv[++a];
    };
    if (arg == "--size")
      options.Size = std::atoi(next());
    else if (arg == "--lookups")
      options.Lookups = static_cast<std::size_t>(std::atoll(next()));
    else if (arg == "--repeat")
      options.Repeat = std::max(1, std::atoi(next()));
    else if (arg == "--threads")
      options.Threads = std::max(1, std::atoi(next()));
    else if (arg == "--csv")
      options.Csv = next();
    else if (arg == "--no-probe")
      options.Probe = false;
    else if (arg == "--no-pyramid")
      options.Pyramid = false;
    else
    {
      std::fprintf(stderr,
        "usage: %s [--size 256] [--lookups 4000000] [--repeat 3] [--threads N] [--csv file] [--no-probe] "
        "[--no-pyramid]\n",
        argv[0]);
      return arg == "--help" ? 0 : 2;
    }
  }
  if (options.Size < 16 || options.Lookups < 1)
  {
    std::fprintf(stderr, "--size must be >= 16 and --lookups >= 1\n");
    return 2;
  }
  openvdb::initialize();
  std::printf("TxkVolumeBenchmark (%s build): %d^3 grid, %zu lookups, best of %d, 1 and %d threads\n",
    TXK_BENCHMARK_BUILD_TYPE, options.Size, options.Lookups, options.Repeat, options.Threads);
  for (const bool shell : { false, true })
  {
    Scene scene = shell ? MakeShell(options.Size) : MakeDense(options.Size);
    std::printf("\n%s: dense form %d x %d x %d (%.1f MB), OpenVDB %.1f MB, texkit sparse %zu bricks %.1f MB\n",
      scene.Name.c_str(), scene.DenseForm.Dims[0], scene.DenseForm.Dims[1], scene.DenseForm.Dims[2],
      scene.DenseForm.Values.size() * 4.0 / 1048576.0, scene.VdbBytes / 1048576.0,
      scene.TxkSparse->NumberOfActiveBricks(), scene.TxkSparse->MemoryBytes() / 1048576.0);
    for (const bool coherent : { false, true })
    {
      const auto points = coherent ? CoherentPoints(scene, options.Lookups, shell, options.Size)
                                   : RandomPoints(scene, options.Lookups, shell, options.Size);
      RunLookups(options, scene, coherent ? "coherent" : "random", points);
    }
    if (options.Pyramid)
      RunPyramids(options, scene);
  }
  CheckTargets(options);
  if (!options.Csv.empty())
    WriteCsv(options.Csv);
  return CheckAccuracy() && !PyramidMismatch ? 0 : 1;
}

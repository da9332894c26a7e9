// TxkAtlasBenchmark: time and quality of Texkit's texture atlas (txk::ComputeAtlas) on real meshes
// from assimp-testmodels and on analytic spheres of growing size, next to xatlas's published
// figures (measured on a 2-core Xeon VM, one core, default options; see /work/shared/ANCHORS.md):
// xatlas is not installable here (not in Debian), so it is not run.
//
// Build Release, then run:
//   ninja -C build TxkAtlasBenchmark
//   build/bin/TxkAtlasBenchmark --csv atlas-benchmark.csv
// Options: --smoke (two small inputs, for the bench-smoke test), --max-triangles N (skip larger
// analytic inputs, and the isosurface below 1300000; default 1300000), --resolution R (default
// 1024), --mip-levels L (default 2: a 4-texel gutter), --max-deviation DEGREES (the charts'
// normal limit, default the library's), --models DIR (default /usr/share/assimp/models), --mri
// FILE (default /usr/share/mricron/templates/ch2.nii.gz), --csv FILE, --repeat N
// (timed runs for inputs under 200k triangles, median reported; default 3), --only TEXT (only
// the inputs whose name contains TEXT, e.g. for a profile), --images DIR (writes each packed
// atlas there as a PPM, one colour per chart), --rigid N (as-rigid-as-possible iterations after
// each conformal map, default 0), --max-packing-grid CELLS (the packer's finest working grid,
// default 1024), --threads N (default 1: charts are flattened, and two chart sets compared by
// packing are packed, on N vtkSMPTools STDThread threads; the atlases are the same for any N).
//
// Inputs: PLY/Wuson.ply, OBJ/spider.obj, STL/sphereWithHole.stl and STL/3DSMaxExport.STL, read
// with VTK's readers, exact duplicate points merged (vtkCleanPolyData, tolerance 0: the
// numbers stay comparable with earlier runs; ComputeAtlas would merge them itself, which the
// repair line's "merged points" counts) and triangulated; smooth UV spheres (rings r, 2r
// segments, 4r^2 - 2r triangles, poles as single points) of about 10k, 100k, 211k (where
// xatlas crashes) and 1M triangles; bumpy spheres
// (radius 1 + 0.05 sin(12 theta) sin(12 phi), the same tessellation) of about 100k and 1M; and
// the isosurface of a real head MRI (mricron-data's ch2.nii.gz at grey level 40, flying edges):
// 1.27M triangles with the scan's noise, thousands of small charts; and a flat strip 100 times
// longer than wide (200 x 2 squares), a chart that alone would bound the packing.
// Columns: triangles kept, seconds (wall clock; the median of --repeat runs), the same run's
// CPU seconds (with one thread this thread's CPU clock, what to compare when the cores are
// shared; with --threads the process's, all threads together),
// the phases of the last run (charting / parameterization / packing / evaluation, wall clock),
// charts, normalized L2 and Linf stretch (Sander et al.), area-weighted conformal (Gamma/gamma)
// and area (max(r, 1/r)) distortion, utilization of [0,1]^2, flipped triangles, overlapping
// triangle pairs. Then, per analytic family run at several sizes, the growth
// exponent k of seconds ~ triangles^k (CPU seconds; wall clock with --threads), pairwise and
// fitted. Timing is never asserted; the program exits 3 when any input has a flipped triangle or an overlap, 4 when an atlas fails.
#include "txk/Atlas.h"
#include "vtkTxkSMPParallelFor.h"

#include "vtkCellArray.h"
#include "vtkCleanPolyData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdTypeArray.h"
#include "vtkNIFTIImageReader.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <time.h> // clock_gettime

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{

constexpr double Pi = 3.14159265358979323846;
// The grey level of ch2.nii.gz's isosurface (its range is 0..254): the head's skin with the
// scan's noise, 1.27M triangles in 867 pieces, 425 of them under 10 triangles.
constexpr double MriIsoValue = 40.0;
constexpr double MriTriangles = 1300000; // at most, for --max-triangles

struct Mesh
{
  std::string Name;
  std::vector<double> Points;
  std::vector<txk::SeamIndex> Triangles;
  // xatlas's figures for this input, when ANCHORS.md has them (seconds, L2, utilization; or a
  // note).
  std::string Anchor;
};

// A flat strip `length` x 1 units of columns x rows squares, two triangles each (a road, a
// wall): one chart that alone would bound the packing.
Mesh Strip(const std::string& name, double length, int columns, int rows)
{
  Mesh mesh;
  mesh.Name = name;
  for (int j = 0; j <= rows; ++j)
  {
    for (int i = 0; i <= columns; ++i)
    {
      mesh.Points.insert(mesh.Points.end(), { length * i / columns, double(j) / rows, 0.0 });
    }
  }
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < columns; ++i)
    {
      const txk::SeamIndex a = j * (columns + 1) + i, b = a + 1, c = a + columns + 1, d = c + 1;
      mesh.Triangles.insert(mesh.Triangles.end(), { a, b, d, a, d, c });
    }
  }
  return mesh;
}

Mesh Sphere(const std::string& name, int rings, double bump)
{
  Mesh mesh;
  mesh.Name = name;
  const int segments = 2 * rings;
  auto add = [&mesh](double theta, double phi, double radius) {
    mesh.Points.insert(mesh.Points.end(), { radius * std::sin(theta) * std::cos(phi),
                                            radius * std::sin(theta) * std::sin(phi),
                                            radius * std::cos(theta) });
  };
  add(0.0, 0.0, 1.0);
  for (int r = 1; r < rings; ++r)
  {
    const double theta = Pi * r / rings;
    for (int s = 0; s < segments; ++s)
    {
      const double phi = 2 * Pi * s / segments;
      add(theta, phi, 1.0 + bump * std::sin(12 * theta) * std::sin(12 * phi));
    }
  }
  add(Pi, 0.0, 1.0);
  const txk::SeamIndex north = 0, south = 1 + static_cast<txk::SeamIndex>(rings - 1) * segments;
  auto ring = [segments](int r, int s) {
    return 1 + static_cast<txk::SeamIndex>(r - 1) * segments + (s % segments);
  };
  auto tri = [&mesh](txk::SeamIndex a, txk::SeamIndex b, txk::SeamIndex c) {
    mesh.Triangles.insert(mesh.Triangles.end(), { a, b, c });
  };
  for (int s = 0; s < segments; ++s)
  {
    tri(north, ring(1, s), ring(1, s + 1));
    tri(south, ring(rings - 1, s + 1), ring(rings - 1, s));
  }
  for (int r = 1; r + 1 < rings; ++r)
  {
    for (int s = 0; s < segments; ++s)
    {
      tri(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1));
      tri(ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
    }
  }
  return mesh;
}

// Rings for about n triangles (4 r^2 - 2 r).
int RingsFor(double triangles)
{
  return static_cast<int>(std::lround((2.0 + std::sqrt(4.0 + 16.0 * triangles)) / 8.0));
}

bool ReadModel(const std::string& path, Mesh& mesh)
{
  vtkSmartPointer<vtkPolyDataAlgorithm> reader;
  const std::string lower = [&path] {
    std::string s = path;
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
  }();
  auto endsWith = [&lower](const char* suffix) {
    const std::string s(suffix);
    return lower.size() >= s.size() && lower.compare(lower.size() - s.size(), s.size(), s) == 0;
  };
  if (endsWith(".ply"))
  {
    auto r = vtkSmartPointer<vtkPLYReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (endsWith(".obj"))
  {
    auto r = vtkSmartPointer<vtkOBJReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (endsWith(".stl"))
  {
    auto r = vtkSmartPointer<vtkSTLReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (endsWith(".nii.gz") || endsWith(".nii"))
  {
    // A volume: its isosurface at MriIsoValue, as a user contours a scan before texturing it.
    auto volume = vtkSmartPointer<vtkNIFTIImageReader>::New();
    volume->SetFileName(path.c_str());
    auto contour = vtkSmartPointer<vtkFlyingEdges3D>::New();
    contour->SetInputConnection(volume->GetOutputPort());
    contour->SetValue(0, MriIsoValue);
    contour->ComputeNormalsOff();
    contour->ComputeGradientsOff();
    contour->ComputeScalarsOff();
    reader = contour;
  }
  else
  {
    return false;
  }
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(reader->GetOutputPort());
  clean->SetTolerance(0.0);
  clean->PointMergingOn();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  vtkPolyData* poly = triangles->GetOutput();
  if (!poly || poly->GetNumberOfPolys() == 0)
  {
    return false;
  }
  mesh.Points.resize(3 * static_cast<std::size_t>(poly->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < poly->GetNumberOfPoints(); ++p)
  {
    poly->GetPoint(p, mesh.Points.data() + 3 * p);
  }
  vtkCellArray* polys = poly->GetPolys();
  vtkNew<vtkIdList> ids;
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    if (ids->GetNumberOfIds() == 3)
    {
      mesh.Triangles.insert(mesh.Triangles.end(), { ids->GetId(0), ids->GetId(1), ids->GetId(2) });
    }
  }
  return true;
}

// CPU seconds of this thread: unlike the wall clock, not inflated when other processes share
// the cores (the machine's 2 cores are often busy with builds).
double ThreadSeconds(clockid_t clock = CLOCK_THREAD_CPUTIME_ID)
{
  timespec now{};
  clock_gettime(clock, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Writes the packed atlas as a binary PPM (one colour per chart, gutter and free texels black),
// to look at how the charts nest.
void WriteAtlasImage(const std::string& path, const txk::AtlasResult& result, int resolution)
{
  std::vector<unsigned char> image(3 * static_cast<std::size_t>(resolution) * resolution, 0);
  const std::size_t numTriangles = result.ChartOfTriangle.size();
  for (std::size_t t = 0; t < numTriangles; ++t)
  {
    const std::int32_t chart = result.ChartOfTriangle[t];
    if (chart < 0)
    {
      continue;
    }
    const unsigned hash = static_cast<unsigned>(chart) * 2654435761U;
    const unsigned char colour[3] = { static_cast<unsigned char>(64 + (hash >> 8) % 192),
      static_cast<unsigned char>(64 + (hash >> 16) % 192),
      static_cast<unsigned char>(64 + (hash >> 24) % 192) };
    double x[3], y[3];
    for (int k = 0; k < 3; ++k)
    {
      const txk::SeamIndex v = result.Triangles[3 * t + k];
      x[k] = result.UV[2 * v] * resolution;
      y[k] = result.UV[2 * v + 1] * resolution;
    }
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({ x[0], x[1], x[2] }))));
    const int x1 = std::min(resolution - 1, static_cast<int>(std::ceil(std::max({ x[0], x[1], x[2] }))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({ y[0], y[1], y[2] }))));
    const int y1 = std::min(resolution - 1, static_cast<int>(std::ceil(std::max({ y[0], y[1], y[2] }))));
    const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    for (int py = y0; py <= y1; ++py)
    {
      for (int px = x0; px <= x1; ++px)
      {
        const double cx = px + 0.5, cy = py + 0.5;
        bool inside = true;
        for (int k = 0; k < 3; ++k)
        {
          const int a = k, b = (k + 1) % 3;
          const double edge = (x[b] - x[a]) * (cy - y[a]) - (y[b] - y[a]) * (cx - x[a]);
          inside = inside && edge * area >= 0.0;
        }
        if (inside)
        {
          unsigned char* out = &image[3 * (static_cast<std::size_t>(resolution - 1 - py) * resolution + px)];
          out[0] = colour[0];
          out[1] = colour[1];
          out[2] = colour[2];
        }
      }
    }
  }
  std::ofstream file(path, std::ios::binary);
  file << "P6\n" << resolution << " " << resolution << "\n255\n";
  file.write(reinterpret_cast<const char*>(image.data()), static_cast<std::streamsize>(image.size()));
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

} // namespace

int main(int argc, char* argv[])
{
  bool smoke = false;
  double maxTriangles = MriTriangles;
  int repeat = 3;
  int threads = 1;
  std::string models = "/usr/share/assimp/models";
  std::string mri = "/usr/share/mricron/templates/ch2.nii.gz"; // mricron-data
  std::string csvPath;
  std::string only; // run only the inputs whose name contains this
  std::string imageDir; // when set, each input's packed atlas is written there as a PPM
  txk::AtlasOptions options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::cerr << "missing value after " << arg << "\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (arg == "--smoke")
    {
      smoke = true;
    }
    else if (arg == "--max-triangles")
    {
      maxTriangles = std::stod(next());
    }
    else if (arg == "--resolution")
    {
      options.Resolution = std::stoi(next());
    }
    else if (arg == "--mip-levels")
    {
      options.MipLevels = std::stoi(next());
    }
    else if (arg == "--max-deviation")
    {
      options.MaxNormalDeviationDegrees = std::stod(next());
    }
    else if (arg == "--mri")
    {
      mri = next();
    }
    else if (arg == "--models")
    {
      models = next();
    }
    else if (arg == "--csv")
    {
      csvPath = next();
    }
    else if (arg == "--images")
    {
      imageDir = next();
    }
    else if (arg == "--only")
    {
      only = next();
    }
    else if (arg == "--repeat")
    {
      repeat = std::max(1, std::stoi(next()));
    }
    else if (arg == "--max-packing-grid")
    {
      options.MaxPackingGrid = std::stoi(next());
    }
    else if (arg == "--rigid")
    {
      options.RigidIterations = std::stoi(next());
    }
    else if (arg == "--threads")
    {
      threads = std::max(1, std::stoi(next()));
    }
    else
    {
      std::cerr << "unknown option " << arg << "\n";
      return 2;
    }
  }

  struct Input
  {
    std::string Name, File, Anchor;
    int Rings = 0;
    double Bump = 0.0;
    double StripLength = 0.0; // > 0: a flat strip this many times longer than wide
  };
  std::vector<Input> inputs;
  inputs.push_back({ "Wuson.ply", "PLY/Wuson.ply", "xatlas 0.17 s, L2 1.017, util 65%" });
  if (!smoke)
  {
    inputs.push_back({ "spider.obj", "OBJ/spider.obj", "" });
    inputs.push_back({ "sphereWithHole.stl", "STL/sphereWithHole.stl", "" });
    inputs.push_back({ "3DSMaxExport.STL", "STL/3DSMaxExport.STL", "" });
    inputs.push_back({ "flat strip 100:1", "", "", 0, 0.0, 100.0 });
    if (maxTriangles >= MriTriangles)
    {
      inputs.push_back({ "ch2 isosurface", mri, "" });
    }
  }
  const std::vector<double> smoothSizes =
    smoke ? std::vector<double>{ 10000 } : std::vector<double>{ 10000, 100000, 211000, 1000000 };
  for (double size : smoothSizes)
  {
    if (size <= maxTriangles)
    {
      inputs.push_back({ "uv sphere", "", size >= 211000 ? "xatlas segfaults (>= 211k)" : "",
        RingsFor(size), 0.0 });
    }
  }
  if (!smoke)
  {
    for (double size : { 100000.0, 1000000.0 })
    {
      if (size <= maxTriangles)
      {
        inputs.push_back({ "bumpy sphere", "",
          size < 500000 ? "xatlas 17 s, L2 1.135, util 74%" : "xatlas 700 s, L2 1.215, util 74%",
          RingsFor(size), 0.05 });
      }
    }
  }

  std::ofstream csv;
  if (!csvPath.empty())
  {
    csv.open(csvPath);
    csv << "input,triangles,seconds,cpu_seconds,chart_s,parameterize_s,pack_s,evaluate_s,charts,l2,linf,"
           "conformal,area,utilization,flipped,overlaps,gutter,resolution,xatlas\n";
  }
  if (threads > 1)
  {
    options.Parallel = vtkTxk::SMPParallelFor(1); // as vtkTxkTextureAtlas does
  }
  const clockid_t cpuClock = threads > 1 ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_THREAD_CPUTIME_ID;
  std::printf("Texture atlas, %dx%d, gutter %.0f texels (%d mip levels), %s\n",
    options.Resolution, options.Resolution, txk::AtlasGutterTexels(options), options.MipLevels,
    threads > 1 ? (std::to_string(threads) + " threads (cpu s: all of them)").c_str()
                : "one thread");
  std::printf("%-20s %9s %8s %8s %28s %6s %6s %7s %6s %6s %6s %5s %5s  %s\n", "input",
    "triangles", "seconds", "cpu s", "(chart/param/pack/eval)", "charts", "L2", "Linf", "confor", "area", "util%",
    "flip", "ovl", "xatlas (ANCHORS.md)");
  int status = 0;
  // (input name, triangles, CPU seconds) of every run, for the growth summary.
  struct Timing
  {
    std::string Name;
    double Triangles, Seconds;
  };
  std::vector<Timing> timings;
  for (const Input& input : inputs)
  {
    if (!only.empty() && input.Name.find(only) == std::string::npos)
    {
      continue;
    }
    Mesh mesh;
    if (!input.File.empty())
    {
      const bool absolute = input.File.front() == '/';
      if (!ReadModel(absolute ? input.File : models + "/" + input.File, mesh))
      {
        std::printf("%-20s (not readable: %s%s; install %s)\n", input.Name.c_str(),
          absolute ? "" : (models + "/").c_str(), input.File.c_str(),
          absolute ? "mricron-data" : "assimp-testmodels");
        continue;
      }
      mesh.Name = input.Name;
    }
    else if (input.StripLength > 0.0)
    {
      mesh = Strip(input.Name, input.StripLength, 200, 2);
    }
    else
    {
      mesh = Sphere(input.Name, input.Rings, input.Bump);
    }
    txk::AtlasMesh view;
    view.NumberOfPoints = static_cast<txk::SeamIndex>(mesh.Points.size() / 3);
    view.Points = mesh.Points.data();
    view.NumberOfTriangles = static_cast<txk::SeamIndex>(mesh.Triangles.size() / 3);
    view.Triangles = mesh.Triangles.data();
    const int runs = view.NumberOfTriangles < 200000 ? repeat : 1;
    std::vector<double> seconds, cpuSeconds;
    txk::AtlasResult result;
    for (int run = 0; run < runs; ++run)
    {
      const auto start = std::chrono::steady_clock::now();
      const double cpuStart = ThreadSeconds(cpuClock);
      vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads, threads > 1 ? "STDThread" : "Sequential", false },
        [&]() { result = txk::ComputeAtlas(view, options); });
      cpuSeconds.push_back(ThreadSeconds(cpuClock) - cpuStart);
      seconds.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    if (!result.Success)
    {
      std::printf("%-20s %9lld  atlas failed: %s\n", mesh.Name.c_str(),
        static_cast<long long>(view.NumberOfTriangles), result.Error.c_str());
      status = 4;
      continue;
    }
    const txk::AtlasEvaluation& e = result.Evaluation;
    const long long kept = static_cast<long long>(e.Triangles.size());
    const double time = Median(seconds);
    const double cpuTime = Median(cpuSeconds);
    timings.push_back({ mesh.Name, static_cast<double>(kept), threads > 1 ? time : cpuTime });
    char phases[64];
    std::snprintf(phases, sizeof(phases), "%.3f/%.3f/%.3f/%.3f", result.ChartSeconds,
      result.ParameterizeSeconds, result.PackSeconds, result.EvaluateSeconds);
    std::printf("%-20s %9lld %8.3f %8.3f %28s %6d %6.3f %7.3f %6.3f %6.3f %6.1f %5lld %5lld  %s\n",
      mesh.Name.c_str(), kept, time, cpuTime, phases, result.NumberOfCharts, e.L2, e.Linf, e.Conformal,
      e.Area, 100.0 * e.Utilization, static_cast<long long>(e.Flipped),
      static_cast<long long>(e.OverlappingPairs), input.Anchor.c_str());
    std::printf("%-20s   repair: %lld merged points, %lld bad, %lld degenerate, %lld duplicate; %lld non-manifold and %lld "
                "inconsistent edges; splits: %lld disk, %lld flip/overlap, %lld low fill, %lld stretch; %lld planar fallbacks; %lld merges (%lld by attaching); %lld long charts cut\n",
      "", static_cast<long long>(result.MergedPoints), static_cast<long long>(result.DroppedBadIndex),
      static_cast<long long>(result.DroppedDegenerate), static_cast<long long>(result.DroppedDuplicate),
      static_cast<long long>(result.NonManifoldEdges), static_cast<long long>(result.InconsistentEdges),
      static_cast<long long>(result.DiskSplits), static_cast<long long>(result.FlipSplits),
      static_cast<long long>(result.FillSplits), static_cast<long long>(result.StretchSplits),
      static_cast<long long>(result.PlanarFallbacks), static_cast<long long>(result.FlatMerges),
      static_cast<long long>(result.Attached), static_cast<long long>(result.LongChartCuts));
    std::fflush(stdout);
    if (csv)
    {
      csv << mesh.Name << "," << kept << "," << time << "," << cpuTime << "," << result.ChartSeconds << ","
          << result.ParameterizeSeconds << "," << result.PackSeconds << ","
          << result.EvaluateSeconds << "," << result.NumberOfCharts << "," << e.L2 << "," << e.Linf
          << "," << e.Conformal << "," << e.Area << "," << e.Utilization << "," << e.Flipped << ","
          << e.OverlappingPairs << "," << result.GutterTexels << "," << options.Resolution << ",\""
          << input.Anchor << "\"\n";
    }
    if (!imageDir.empty())
    {
      std::string file = mesh.Name + "-" + std::to_string(kept) + ".ppm";
      std::replace(file.begin(), file.end(), ' ', '_');
      WriteAtlasImage(imageDir + "/" + file, result, options.Resolution);
    }
    if (e.Flipped != 0 || e.OverlappingPairs != 0)
    {
      status = status == 0 ? 3 : status;
    }
  }
  // Growth: for every analytic family run at 2 or more sizes, the exponent k of
  // seconds ~ triangles^k between consecutive sizes and fitted over all of them (least squares
  // in log-log; CPU seconds). k near 1 is linear; n log n gives about 1.1 over these sizes.
  std::vector<std::string> families;
  for (const Timing& t : timings)
  {
    if (std::find(families.begin(), families.end(), t.Name) == families.end())
    {
      families.push_back(t.Name);
    }
  }
  for (const std::string& family : families)
  {
    std::vector<Timing> runs;
    for (const Timing& t : timings)
    {
      if (t.Name == family && t.Seconds > 0.0)
      {
        runs.push_back(t);
      }
    }
    if (runs.size() < 2)
    {
      continue;
    }
    std::printf("growth %-14s", family.c_str());
    double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < runs.size(); ++i)
    {
      const double x = std::log(runs[i].Triangles), y = std::log(runs[i].Seconds);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      std::printf(" %.0fk: %.3f s (%.2f us/triangle)", runs[i].Triangles / 1000.0, runs[i].Seconds,
        1e6 * runs[i].Seconds / runs[i].Triangles);
      if (i > 0)
      {
        std::printf(" k=%.2f", std::log(runs[i].Seconds / runs[i - 1].Seconds) /
            std::log(runs[i].Triangles / runs[i - 1].Triangles));
      }
      std::printf(";");
    }
    const double n = static_cast<double>(runs.size());
    std::printf(" fitted k=%.2f\n", (n * sxy - sx * sy) / (n * sxx - sx * sx));
  }
  return status;
}

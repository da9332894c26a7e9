// TxkMappingBenchmark: throughput of Texkit's texture-coordinate mappings against VTK's
// vtkTextureMapToPlane / vtkTextureMapToCylinder / vtkTextureMapToSphere, measured in the same run.
//
// Build Release, then run:
//   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release && ninja -C build TxkMappingBenchmark
//   build/bin/TxkMappingBenchmark --points 1000000 --repeat 7 --csv mapping-benchmark.csv
// Options: --points N (target size of each input, default 1000000), --repeat R (timed runs,
// median reported, default 7), --warmup W (untimed runs first, default 1), --threads LIST
// (comma separated, default "1,<nproc>"), --inputs sphere,mesh, --mesh FILE.ply, --csv FILE.
//
// Inputs: a vtkSphereSource with theta = phi resolution r, 2 + r(r - 2) points, and a real scanned-
// style mesh (assimp's Wuson.ply: duplicate vertices merged, triangulated, Loop-subdivided until it
// has at least N points). Both keep VTK's default float points.
//
// Methods: "vtk plane/cylinder/sphere" get the explicit frame (AutomaticXxxGeneration off,
// PreventSeam off: u covers 0..1 once around, as Texkit's does); "txk ..." get the same frame,
// "no-split" with SeamMode NO_SPLIT (same topology as VTK), "split" with the default SPLIT_SEAM
// (and SPLIT_POLES). "auto" rows run each library's own automatic mode with its defaults (VTK: an
// OBB axis / the mean of the points, PreventSeam on; Texkit: area-weighted principal axes /
// centroid): different frames, so compare those rows as "time to texture with the defaults".
// Targets (issue 3, one thread): txk no-split >= 2x the VTK explicit filter, txk split >= 1x.
//
// Threads: ParaView's VTK defaults to the Sequential SMP backend (no threads at all). Unless
// VTK_SMP_BACKEND_IN_USE is set, the benchmark switches to STDThread, whose thread count
// vtkSMPTools::Initialize(n) changes at run time: the program prints, per thread count,
// GetEstimatedNumberOfThreads() and how many distinct threads a vtkSMPTools::For really ran on,
// so one run measures every count. To measure VTK's default backend instead, run
//   VTK_SMP_BACKEND_IN_USE=Sequential build/bin/TxkMappingBenchmark --threads 1
// (VTK's own mapping filters are serial loops either way).
//
// Each method runs on one fixed input through SetInputData; a run is Modified() + Update(), so the
// output copy and the array allocation are timed too, as a pipeline would pay them. Throughput is
// input points per second. "ratio" is this method's throughput over its VTK anchor's (same input,
// same thread count, same frame where VTK can take one). Texkit methods that compute the same
// formula as a VTK method are checked against it: the largest |du|, |dv| is printed and a
// difference above 1e-5 makes the program exit with status 3. Timing itself is never asserted.
#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToPlane.h"
#include "vtkTxkTextureMapToSphere.h"

#include "vtkCleanPolyData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAlgorithm.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkLoopSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTextureMapToCylinder.h"
#include "vtkTextureMapToPlane.h"
#include "vtkTextureMapToSphere.h"
#include "vtkTriangleFilter.h"
#include "vtkVersion.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef TXK_BENCHMARK_DEFAULT_MESH
#define TXK_BENCHMARK_DEFAULT_MESH "/usr/share/assimp/models/PLY/Wuson.ply"
#endif
#ifndef TXK_BENCHMARK_BUILD_TYPE
#define TXK_BENCHMARK_BUILD_TYPE "unknown"
#endif

namespace
{
struct Options
{
  vtkIdType Points = 1000000;
  int Repeat = 7;
  int Warmup = 1;
  std::vector<int> Threads;
  std::vector<std::string> Inputs{ "sphere", "mesh" };
  std::string MeshFile = TXK_BENCHMARK_DEFAULT_MESH;
  std::string CsvFile;
  std::vector<std::string> Methods; // empty: all
};

// The explicit frames given to VTK and Texkit alike, derived from the input's bounding box.
struct Frames
{
  double Center[3];       // bounding-box centre: sphere centre, on the cylinder axis
  double PlaneOrigin[3];  // xy plane at the box's bottom: (u,v) spans the box in x and y
  double PlanePoint1[3];
  double PlanePoint2[3];
  double AxisPoint1[3];   // cylinder axis through the centre along the box's longest side
  double AxisPoint2[3];
  double Reference[3];    // theta = 0 direction as VTK's cylinder picks it (x, or y for an x axis)
};

struct Input
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Data;
  Frames Frame;
};

// How a Texkit result is compared with VTK's. For the angular maps u is compared modulo 1 (the
// seam may put a point at 0 in one and at 1 in the other), and not at all on the axis line, where
// theta is undefined and the two libraries pick different values (Texkit 0, VTK 0.25).
enum class Compare
{
  None,
  Plane,
  CylinderAngles, // axis line AxisPoint1-AxisPoint2
  SphereAngles,   // polar axis: the z line through Center
};

struct Method
{
  std::string Name;
  std::string Anchor;         // VTK method this one is compared with; empty for the anchors
  double TargetRatio = 0.0;   // issue 3's one-thread target against Anchor (0: none)
  std::string SameResultAs;   // VTK method whose u,v this one must reproduce (empty: not checked)
  Compare Comparison = Compare::None;
  std::function<vtkSmartPointer<vtkDataSetAlgorithm>(const Frames&)> Make;
};

struct Result
{
  std::string Method;
  std::string Input;
  vtkIdType Points = 0;
  vtkIdType OutputPoints = 0;
  int Threads = 0;
  double MedianMs = 0, MinMs = 0, MaxMs = 0;
  double MPointsPerSecond = 0;
  double Ratio = 0; // 0: no anchor
  std::string Anchor;
  double TargetRatio = 0;
};

struct Check
{
  std::string Method, Reference, Input;
  int Threads;
  double MaxDu, MaxDv;
  vtkIdType SkippedU; // points on the axis line
  bool Passed;
};

constexpr double CheckTolerance = 1e-5;

[[noreturn]] void Usage(const char* program, int status)
{
  std::cerr << "usage: " << program
            << " [--points N] [--repeat R] [--warmup W] [--threads 1,2,...]"
               " [--inputs sphere,mesh] [--mesh FILE.ply] [--csv FILE] [--methods NAME,...]\n"
               "--methods keeps the methods whose names contain one of the words, and their VTK anchors\n";
  std::exit(status);
}

std::vector<std::string> SplitList(const std::string& text)
{
  std::vector<std::string> items;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    if (!item.empty())
    {
      items.push_back(item);
    }
  }
  return items;
}

Options ParseOptions(int argc, char* argv[])
{
  Options options;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::cerr << arg << " needs a value\n";
        Usage(argv[0], 2);
      }
      return argv[++i];
    };
    try
    {
      if (arg == "--points")
        options.Points = std::stoll(value());
      else if (arg == "--repeat")
        options.Repeat = std::stoi(value());
      else if (arg == "--warmup")
        options.Warmup = std::stoi(value());
      else if (arg == "--threads")
      {
        options.Threads.clear();
        for (const auto& item : SplitList(value()))
          options.Threads.push_back(std::stoi(item));
      }
      else if (arg == "--inputs")
        options.Inputs = SplitList(value());
      else if (arg == "--mesh")
        options.MeshFile = value();
      else if (arg == "--csv")
        options.CsvFile = value();
      else if (arg == "--methods")
        options.Methods = SplitList(value());
      else if (arg == "--help" || arg == "-h")
        Usage(argv[0], 0);
      else
      {
        std::cerr << "unknown option " << arg << '\n';
        Usage(argv[0], 2);
      }
    }
    catch (const std::exception&)
    {
      std::cerr << "bad value for " << arg << '\n';
      Usage(argv[0], 2);
    }
  }
  if (options.Points < 10 || options.Repeat < 1 || options.Warmup < 0)
  {
    std::cerr << "--points must be >= 10, --repeat >= 1, --warmup >= 0\n";
    Usage(argv[0], 2);
  }
  for (const auto& input : options.Inputs)
  {
    if (input != "sphere" && input != "mesh")
    {
      std::cerr << "unknown input '" << input << "' (sphere, mesh)\n";
      Usage(argv[0], 2);
    }
  }
  if (options.Threads.empty())
  {
    options.Threads.push_back(1);
    const int cores = static_cast<int>(std::thread::hardware_concurrency());
    if (cores > 1)
      options.Threads.push_back(cores);
  }
  for (int threads : options.Threads)
  {
    if (threads < 1)
    {
      std::cerr << "--threads takes counts >= 1\n";
      Usage(argv[0], 2);
    }
  }
  return options;
}

// center: the sphere's own centre for the sphere input (its bounding box is off-centre for odd
// resolutions), the bounding-box centre (null) for the mesh.
Frames MakeFrames(vtkPolyData* data, const double* center = nullptr)
{
  double b[6];
  data->GetBounds(b);
  Frames f{};
  const double size[3] = { b[1] - b[0], b[3] - b[2], b[5] - b[4] };
  for (int i = 0; i < 3; ++i)
  {
    f.Center[i] = center ? center[i] : 0.5 * (b[2 * i] + b[2 * i + 1]);
  }
  f.PlaneOrigin[0] = b[0];
  f.PlaneOrigin[1] = b[2];
  f.PlaneOrigin[2] = b[4];
  std::copy(f.PlaneOrigin, f.PlaneOrigin + 3, f.PlanePoint1);
  std::copy(f.PlaneOrigin, f.PlaneOrigin + 3, f.PlanePoint2);
  f.PlanePoint1[0] = b[1];
  f.PlanePoint2[1] = b[3];

  // Longest side, ties going to z (a sphere's axis then stays its polar axis).
  int axis = 2;
  for (int i : { 1, 0 })
  {
    if (size[i] > size[axis] * (1.0 + 1e-9))
      axis = i;
  }
  std::copy(f.Center, f.Center + 3, f.AxisPoint1);
  std::copy(f.Center, f.Center + 3, f.AxisPoint2);
  f.AxisPoint1[axis] = b[2 * axis];
  f.AxisPoint2[axis] = b[2 * axis + 1];
  f.Reference[0] = axis == 0 ? 0.0 : 1.0;
  f.Reference[1] = axis == 0 ? 1.0 : 0.0;
  f.Reference[2] = 0.0;
  return f;
}

Input MakeSphere(vtkIdType targetPoints)
{
  // 2 + r(r - 2) points for theta = phi resolution r.
  int resolution = std::max(3, static_cast<int>(std::ceil(1.0 + std::sqrt(double(targetPoints - 1)))));
  while (2 + vtkIdType(resolution) * (resolution - 2) < targetPoints)
    ++resolution;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(resolution);
  sphere->SetPhiResolution(resolution);
  sphere->Update();
  Input input;
  input.Name = "sphere";
  input.Data = sphere->GetOutput();
  const double center[3] = { 0.0, 0.0, 0.0 };
  input.Frame = MakeFrames(input.Data, center);
  std::cout << "input sphere: vtkSphereSource theta = phi resolution " << resolution << ", "
            << input.Data->GetNumberOfPoints() << " points, " << input.Data->GetNumberOfCells()
            << " triangles\n";
  return input;
}

bool MakeMesh(const std::string& fileName, vtkIdType targetPoints, Input* input)
{
  std::ifstream probe(fileName);
  if (!probe)
  {
    std::cerr << "cannot read the mesh " << fileName
              << " (Debian package 'assimp-testmodels', or pass --mesh FILE.ply)\n";
    return false;
  }
  vtkNew<vtkPLYReader> reader;
  reader->SetFileName(fileName.c_str());
  // The PLY stores one vertex per face corner: merge them so subdivision sees a connected surface.
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(triangles->GetOutput());
  const vtkIdType originalPoints = mesh->GetNumberOfPoints();
  // The file's own normals and texture coordinates would only be carried along: drop them so every
  // method copies the same (empty) point data.
  mesh->GetPointData()->Initialize();
  if (originalPoints == 0)
  {
    std::cerr << "the mesh " << fileName << " has no points\n";
    return false;
  }
  int levels = 0;
  std::string how = "Loop";
  while (mesh->GetNumberOfPoints() < targetPoints)
  {
    vtkNew<vtkLoopSubdivisionFilter> loop;
    loop->SetNumberOfSubdivisions(1);
    loop->SetInputData(mesh);
    loop->Update();
    vtkPolyData* refined = loop->GetOutput();
    if (refined->GetNumberOfPoints() <= mesh->GetNumberOfPoints())
    {
      // Loop subdivision refuses some non-manifold surfaces: linear subdivision never does.
      vtkNew<vtkLinearSubdivisionFilter> linear;
      linear->SetNumberOfSubdivisions(1);
      linear->SetInputData(mesh);
      linear->Update();
      refined = linear->GetOutput();
      how = "Loop/linear";
      if (refined->GetNumberOfPoints() <= mesh->GetNumberOfPoints())
      {
        std::cerr << "subdividing " << fileName << " does not add points\n";
        return false;
      }
    }
    auto next = vtkSmartPointer<vtkPolyData>::New();
    next->ShallowCopy(refined);
    mesh = next;
    ++levels;
  }
  input->Name = "mesh";
  input->Data = mesh;
  input->Frame = MakeFrames(mesh);
  std::cout << "input mesh: " << fileName << ", " << originalPoints << " points after merging, "
            << levels << " " << how << " subdivision level(s): " << mesh->GetNumberOfPoints()
            << " points, " << mesh->GetNumberOfCells() << " triangles\n";
  return true;
}

std::vector<Method> MakeMethods()
{
  std::vector<Method> methods;
  // ---- plane ----
  methods.push_back({ "vtk plane", "", 0.0, "", Compare::None, [](const Frames& f) {
                       auto filter = vtkSmartPointer<vtkTextureMapToPlane>::New();
                       filter->AutomaticPlaneGenerationOff();
                       filter->SetOrigin(f.PlaneOrigin);
                       filter->SetPoint1(f.PlanePoint1);
                       filter->SetPoint2(f.PlanePoint2);
                       return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
                     } });
  methods.push_back({ "txk plane", "vtk plane", 2.0, "vtk plane", Compare::Plane, [](const Frames& f) {
                       auto filter = vtkSmartPointer<vtkTxkTextureMapToPlane>::New();
                       filter->SetOrigin(f.PlaneOrigin);
                       double i[3], j[3];
                       for (int k = 0; k < 3; ++k)
                       {
                         i[k] = f.PlanePoint1[k] - f.PlaneOrigin[k];
                         j[k] = f.PlanePoint2[k] - f.PlaneOrigin[k];
                       }
                       filter->SetAxisI(i);
                       filter->SetAxisJ(j);
                       return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
                     } });
  // VTK's default: a least-squares plane, coordinates scaled into SRange x TRange.
  methods.push_back({ "vtk plane auto", "", 0.0, "", Compare::None, [](const Frames&) {
                       auto filter = vtkSmartPointer<vtkTextureMapToPlane>::New();
                       filter->AutomaticPlaneGenerationOn();
                       return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
                     } });

  // ---- cylinder ----
  methods.push_back({ "vtk cylinder", "", 0.0, "", Compare::None, [](const Frames& f) {
                       auto filter = vtkSmartPointer<vtkTextureMapToCylinder>::New();
                       filter->AutomaticCylinderGenerationOff();
                       filter->PreventSeamOff();
                       filter->SetPoint1(f.AxisPoint1);
                       filter->SetPoint2(f.AxisPoint2);
                       return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
                     } });
  // VTK's default: axis from an oriented bounding box, u mirrored (0 -> 1 -> 0) to hide the seam.
  methods.push_back({ "vtk cylinder auto", "", 0.0, "", Compare::None, [](const Frames&) {
                       auto filter = vtkSmartPointer<vtkTextureMapToCylinder>::New();
                       filter->AutomaticCylinderGenerationOn();
                       filter->PreventSeamOn();
                       return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
                     } });

  auto txkCylinder = [](bool automatic, int seamMode) {
    return [automatic, seamMode](const Frames& f) {
      auto filter = vtkSmartPointer<vtkTxkTextureMapToCylinder>::New();
      filter->SetAutomaticFrame(automatic);
      filter->SetSeamMode(seamMode);
      double axis[3];
      for (int k = 0; k < 3; ++k)
        axis[k] = f.AxisPoint2[k] - f.AxisPoint1[k];
      filter->SetBase(f.AxisPoint1);
      filter->SetAxis(axis);
      filter->SetReferenceDirection(f.Reference);
      filter->SetHeight(std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]));
      return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
    };
  };
  methods.push_back({ "txk cylinder no-split", "vtk cylinder", 2.0, "vtk cylinder", Compare::CylinderAngles,
    txkCylinder(false, vtkTxkTextureMapToCylinder::NO_SPLIT) });
  methods.push_back({ "txk cylinder split", "vtk cylinder", 1.0, "", Compare::None,
    txkCylinder(false, vtkTxkTextureMapToCylinder::SPLIT_SEAM) });
  methods.push_back({ "txk cylinder auto no-split", "vtk cylinder auto", 0.0, "", Compare::None,
    txkCylinder(true, vtkTxkTextureMapToCylinder::NO_SPLIT) });
  methods.push_back({ "txk cylinder auto split", "vtk cylinder auto", 0.0, "", Compare::None,
    txkCylinder(true, vtkTxkTextureMapToCylinder::SPLIT_SEAM) });

  // ---- sphere ----
  methods.push_back({ "vtk sphere", "", 0.0, "", Compare::None, [](const Frames& f) {
                       auto filter = vtkSmartPointer<vtkTextureMapToSphere>::New();
                       filter->AutomaticSphereGenerationOff();
                       filter->PreventSeamOff();
                       filter->SetCenter(f.Center);
                       return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
                     } });
  // VTK's default: centre = mean of the points, u mirrored.
  methods.push_back({ "vtk sphere auto", "", 0.0, "", Compare::None, [](const Frames&) {
                       auto filter = vtkSmartPointer<vtkTextureMapToSphere>::New();
                       filter->AutomaticSphereGenerationOn();
                       filter->PreventSeamOn();
                       return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
                     } });
  auto txkSphere = [](int centerMode, int seamMode) {
    return [centerMode, seamMode](const Frames& f) {
      auto filter = vtkSmartPointer<vtkTxkTextureMapToSphere>::New();
      filter->SetAutomaticCenter(centerMode);
      filter->SetSeamMode(seamMode);
      filter->SetCenter(f.Center);
      filter->SetPolarAxis(0.0, 0.0, 1.0);
      filter->SetReferenceDirection(1.0, 0.0, 0.0);
      return vtkSmartPointer<vtkDataSetAlgorithm>(filter);
    };
  };
  methods.push_back({ "txk sphere no-split", "vtk sphere", 2.0, "vtk sphere", Compare::SphereAngles,
    txkSphere(vtkTxkTextureMapToSphere::OFF, vtkTxkTextureMapToSphere::NO_SPLIT) });
  methods.push_back({ "txk sphere split", "vtk sphere", 1.0, "", Compare::None,
    txkSphere(vtkTxkTextureMapToSphere::OFF, vtkTxkTextureMapToSphere::SPLIT_SEAM) });
  // Texkit's default centre is the surface's area-weighted centroid.
  methods.push_back({ "txk sphere auto no-split", "vtk sphere auto", 0.0, "", Compare::None,
    txkSphere(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID, vtkTxkTextureMapToSphere::NO_SPLIT) });
  methods.push_back({ "txk sphere auto split", "vtk sphere auto", 0.0, "", Compare::None,
    txkSphere(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID, vtkTxkTextureMapToSphere::SPLIT_SEAM) });
  return methods;
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Largest |du| and |dv| between two texture-coordinate arrays of the input's points.
void Difference(vtkDataArray* a, vtkDataArray* b, vtkPolyData* input, const Frames& f, Compare comparison,
  double* maxDu, double* maxDv, vtkIdType* skippedU)
{
  *maxDu = *maxDv = 0.0;
  *skippedU = 0;
  double lineStart[3] = { f.Center[0], f.Center[1], f.Center[2] };
  double lineDirection[3] = { 0.0, 0.0, 1.0 };
  if (comparison == Compare::CylinderAngles)
  {
    double length = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      lineStart[k] = f.AxisPoint1[k];
      lineDirection[k] = f.AxisPoint2[k] - f.AxisPoint1[k];
      length += lineDirection[k] * lineDirection[k];
    }
    length = std::sqrt(length);
    for (double& c : lineDirection)
      c /= length;
  }
  const double scale = input->GetLength();
  const vtkIdType n = a->GetNumberOfTuples();
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double dv = std::abs(a->GetComponent(i, 1) - b->GetComponent(i, 1));
    if (!(dv <= *maxDv)) // NaN sticks
      *maxDv = dv;
    double du = std::abs(a->GetComponent(i, 0) - b->GetComponent(i, 0));
    if (comparison != Compare::Plane)
    {
      double p[3], d[3];
      input->GetPoint(i, p);
      for (int k = 0; k < 3; ++k)
        d[k] = p[k] - lineStart[k];
      const double along = d[0] * lineDirection[0] + d[1] * lineDirection[1] + d[2] * lineDirection[2];
      double distance2 = 0.0;
      for (int k = 0; k < 3; ++k)
        distance2 += (d[k] - along * lineDirection[k]) * (d[k] - along * lineDirection[k]);
      if (std::sqrt(distance2) <= 1e-6 * scale)
      {
        ++*skippedU;
        continue;
      }
      du = std::min(du, std::abs(1.0 - du));
    }
    if (!(du <= *maxDu))
      *maxDu = du;
  }
}

// Threads that vtkSMPTools::For really runs on now: proves that Initialize(n) took effect.
int CountWorkerThreads()
{
  std::mutex mutex;
  std::set<std::thread::id> ids;
  vtkSMPTools::For(0, 1 << 14, 1, [&](vtkIdType begin, vtkIdType end) {
    volatile double sink = 0.0;
    for (vtkIdType i = begin; i < end; ++i)
    {
      for (int k = 0; k < 2000; ++k) // enough work per item that every worker gets some
        sink = sink + std::sqrt(double(i + k));
    }
    std::lock_guard<std::mutex> lock(mutex);
    ids.insert(std::this_thread::get_id());
  });
  return static_cast<int>(ids.size());
}

// The methods whose names contain one of the --methods words, plus the VTK methods they are
// compared with (which run first, as they come first in MakeMethods()).
std::vector<Method> SelectMethods(const std::vector<Method>& all, const Options& options)
{
  if (options.Methods.empty())
    return all;
  std::set<std::string> keep;
  for (const Method& method : all)
  {
    for (const auto& word : options.Methods)
    {
      if (method.Name.find(word) != std::string::npos)
      {
        keep.insert(method.Name);
        keep.insert(method.Anchor);
        keep.insert(method.SameResultAs);
      }
    }
  }
  std::vector<Method> selected;
  for (const Method& method : all)
  {
    if (keep.count(method.Name))
      selected.push_back(method);
  }
  return selected;
}

std::string CpuModel()
{
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
  {
    if (line.rfind("model name", 0) == 0)
    {
      const auto colon = line.find(':');
      if (colon != std::string::npos)
        return line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string Fixed(double value, int decimals)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// Other work on the machine skews every timing: say how busy it was.
std::string LoadAverage()
{
  std::ifstream loadavg("/proc/loadavg");
  double one = 0.0;
  return loadavg >> one ? Fixed(one, 2) : std::string("unknown");
}
} // namespace

int main(int argc, char* argv[])
{
  const Options options = ParseOptions(argc, argv);

  // ---- machine facts and SMP backend ----
  const std::string defaultBackend = vtkSMPTools::GetBackend();
  const char* requestedBackend = std::getenv("VTK_SMP_BACKEND_IN_USE");
  if (!requestedBackend && !vtkSMPTools::SetBackend("STDThread"))
  {
    std::cerr << "warning: the STDThread SMP backend is not available; staying on "
              << defaultBackend << '\n';
  }
  std::cout << "TxkMappingBenchmark\n"
            << "machine: " << CpuModel() << ", nproc " << std::thread::hardware_concurrency()
            << ", 1-minute load average " << LoadAverage() << " at start\n"
            << "VTK " << vtkVersion::GetVTKVersion() << ", SMP backend " << vtkSMPTools::GetBackend()
            << " (at start: " << defaultBackend
            << (requestedBackend ? ", from VTK_SMP_BACKEND_IN_USE" : ", this VTK's default") << ")\n"
            << "build type " << TXK_BENCHMARK_BUILD_TYPE << ", " << options.Repeat << " timed run(s) after "
            << options.Warmup << " warm-up run(s), median reported\n";
#ifndef NDEBUG
  std::cout << "warning: assertions are on (not a Release build): timings are not representative\n";
#endif

  std::vector<Input> inputs;
  for (const auto& name : options.Inputs)
  {
    if (name == "sphere")
      inputs.push_back(MakeSphere(options.Points));
    else
    {
      Input mesh;
      if (!MakeMesh(options.MeshFile, options.Points, &mesh))
        return 1;
      inputs.push_back(mesh);
    }
  }

  const std::vector<Method> methods = SelectMethods(MakeMethods(), options);
  std::vector<Result> results;
  std::vector<Check> checks;
  bool failed = false;
  for (const Input& input : inputs)
  {
    for (int threads : options.Threads)
    {
      vtkSMPTools::Initialize(threads);
      const int actualThreads = vtkSMPTools::GetEstimatedNumberOfThreads();
      const int workers = CountWorkerThreads();
      std::cout << "vtkSMPTools::Initialize(" << threads << "): GetEstimatedNumberOfThreads() "
                << actualThreads << ", a vtkSMPTools::For ran on " << workers << " thread(s)\n";
      if (actualThreads != threads || workers > threads)
      {
        std::cerr << "warning: asked vtkSMPTools for " << threads << " thread(s), it reports "
                  << actualThreads << " and used " << workers << '\n';
      }
      std::map<std::string, vtkSmartPointer<vtkDataArray>> tcoords;
      for (const Method& method : methods)
      {
        auto filter = method.Make(input.Frame);
        filter->SetInputData(input.Data);
        std::vector<double> ms;
        for (int run = 0; run < options.Warmup + options.Repeat; ++run)
        {
          filter->Modified();
          const auto start = std::chrono::steady_clock::now();
          filter->Update();
          const auto stop = std::chrono::steady_clock::now();
          if (run >= options.Warmup)
            ms.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
        }
        vtkDataSet* output = filter->GetOutput();
        vtkDataArray* uv = output ? output->GetPointData()->GetTCoords() : nullptr;
        if (!uv || uv->GetNumberOfComponents() != 2 || output->GetNumberOfPoints() == 0)
        {
          std::cerr << "error: " << method.Name << " on " << input.Name
                    << " produced no texture coordinates\n";
          failed = true;
          continue;
        }
        tcoords[method.Name] = uv;

        Result result;
        result.Method = method.Name;
        result.Input = input.Name;
        result.Points = input.Data->GetNumberOfPoints();
        result.OutputPoints = output->GetNumberOfPoints();
        result.Threads = actualThreads;
        result.MedianMs = Median(ms);
        result.MinMs = *std::min_element(ms.begin(), ms.end());
        result.MaxMs = *std::max_element(ms.begin(), ms.end());
        result.MPointsPerSecond = result.Points / (result.MedianMs * 1e-3) * 1e-6;
        result.Anchor = method.Anchor;
        result.TargetRatio = method.TargetRatio;
        results.push_back(result);

        if (!method.SameResultAs.empty() && tcoords.count(method.SameResultAs))
        {
          vtkDataArray* reference = tcoords[method.SameResultAs];
          Check check{ method.Name, method.SameResultAs, input.Name, actualThreads, 0.0, 0.0, 0, false };
          if (reference->GetNumberOfTuples() == uv->GetNumberOfTuples() &&
            uv->GetNumberOfTuples() == input.Data->GetNumberOfPoints())
          {
            Difference(uv, reference, input.Data, input.Frame, method.Comparison, &check.MaxDu,
              &check.MaxDv, &check.SkippedU);
            check.Passed = check.MaxDu <= CheckTolerance && check.MaxDv <= CheckTolerance;
          }
          else
          {
            check.MaxDu = check.MaxDv = NAN;
          }
          checks.push_back(check);
        }
      }
    }
  }

  // Ratios against the anchors of the same input and thread count.
  for (Result& result : results)
  {
    if (result.Anchor.empty())
      continue;
    for (const Result& anchor : results)
    {
      if (anchor.Method == result.Anchor && anchor.Input == result.Input &&
        anchor.Threads == result.Threads)
      {
        result.Ratio = result.MPointsPerSecond / anchor.MPointsPerSecond;
      }
    }
  }

  // ---- the table ----
  std::printf("\n%-26s %-7s %10s %7s %10s %11s %7s  %-18s %s\n", "method", "input", "points", "threads",
    "median ms", "M points/s", "ratio", "vs VTK anchor", "1-thread target");
  std::printf("%s\n", std::string(120, '-').c_str());
  for (const Result& r : results)
  {
    std::string target = "-";
    if (r.TargetRatio > 0 && r.Threads == 1 && r.Ratio > 0)
      target = ">= " + Fixed(r.TargetRatio, 0) + "x " + (r.Ratio >= r.TargetRatio ? "met" : "NOT met");
    std::string points = std::to_string(r.Points);
    if (r.OutputPoints != r.Points)
      points += " -> " + std::to_string(r.OutputPoints);
    std::printf("%-26s %-7s %10s %7d %10.2f %11.2f %7s  %-18s %s\n", r.Method.c_str(), r.Input.c_str(),
      points.c_str(), r.Threads, r.MedianMs, r.MPointsPerSecond,
      r.Ratio > 0 ? Fixed(r.Ratio, 2).c_str() : "-", r.Anchor.empty() ? "(anchor)" : r.Anchor.c_str(),
      target.c_str());
  }

  std::printf("\nresult checks (Texkit against VTK where the formulas agree, tolerance %g):\n", CheckTolerance);
  for (const Check& c : checks)
  {
    std::printf("  %-22s vs %-14s %-7s %d thread(s): max |du| %.3g, max |dv| %.3g  %s", c.Method.c_str(),
      c.Reference.c_str(), c.Input.c_str(), c.Threads, c.MaxDu, c.MaxDv, c.Passed ? "ok" : "MISMATCH");
    if (c.SkippedU > 0)
      std::printf(" (u not compared at %lld point(s) on the axis)", static_cast<long long>(c.SkippedU));
    std::printf("\n");
    if (!c.Passed)
      failed = true;
  }

  if (!options.CsvFile.empty())
  {
    std::ofstream csv(options.CsvFile);
    if (!csv)
    {
      std::cerr << "error: cannot write " << options.CsvFile << '\n';
      return 1;
    }
    csv << "method,input,points,output_points,threads,median_ms,min_ms,max_ms,mpoints_per_s,ratio,anchor,"
           "target_ratio,backend\n";
    for (const Result& r : results)
    {
      csv << r.Method << ',' << r.Input << ',' << r.Points << ',' << r.OutputPoints << ',' << r.Threads << ','
          << r.MedianMs << ',' << r.MinMs << ',' << r.MaxMs << ',' << r.MPointsPerSecond << ','
          << (r.Ratio > 0 ? std::to_string(r.Ratio) : "") << ',' << r.Anchor << ','
          << (r.TargetRatio > 0 ? std::to_string(r.TargetRatio) : "") << ',' << vtkSMPTools::GetBackend()
          << '\n';
    }
    std::cout << "\nwrote " << options.CsvFile << '\n';
  }
  if (failed)
  {
    std::cerr << "error: a method failed or a result check did not pass\n";
    return 3;
  }
  return 0;
}

// txk-map: applies one of Texkit's texture mappings to a mesh file and writes the result with its
// texture coordinates. Run `txk-map --help` for the options.
#include "TxkPLYCheck.h"
#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToPlane.h"
#include "vtkTxkTextureMapToSphere.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkFloatArray.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkGenericDataObjectWriter.h"
#include "vtkGeometryFilter.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOBJWriter.h"
#include "vtkOutputWindow.h"
#include "vtkPLYReader.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

const char* const Usage = R"(Usage: txk-map --in MESH --out MAPPED [MAPPING] [OPTIONS]

Applies a Texkit texture mapping to a mesh and writes the mesh with its texture coordinates.

Files (the format follows the extension, case-insensitive):
  --in FILE       .vtk (legacy), .vtp, .ply, .obj or .stl
  --out FILE      .vtk (legacy), .vtp, .ply or .obj; PLY stores the coordinates as the vertex
                  properties u and v, OBJ as vt lines

Mapping (one of them; default --plane auto):
  --plane auto    the least-squares plane of the mesh; (u,v) spans [0,1]x[0,1]
  --plane bbox    the plane of the two largest bounding-box extents, from its minimum corner
  --plane OX,OY,OZ,IX,IY,IZ,JX,JY,JZ
                  the plane O + s*i + t*j: origin O and axes i and j (9 numbers)
  --cylinder auto a cylinder fitted to the mesh (its principal axes and extent)
  --cylinder BX,BY,BZ,AX,AY,AZ,RX,RY,RZ,H
                  base point B on the axis, axis direction A, reference direction R (theta = 0)
                  and height H (10 numbers)
  --sphere auto   a sphere about the mesh's area-weighted centroid, polar axis +z
  --sphere bbox   a sphere about the centre of the mesh's bounding box, polar axis +z
  --sphere CX,CY,CZ,PX,PY,PZ,RX,RY,RZ
                  centre C, polar axis P and reference direction R (9 numbers)

Options:
  --s-range S0,S1 plane only: u = (s - S0)/(S1 - S0) (default 0,1)
  --t-range T0,T1 plane only: v = (t - T0)/(T1 - T0) (default 0,1)
  --seams split|none
                  cylinder and sphere: duplicate the points along the seam u = 1 so that no
                  face interpolates across it (split, default) or keep the mesh as it is (none)
  --poles split|keep
                  cylinder and sphere, with --seams split: give every face its own copy of a
                  point on the axis (split, default) or share it (keep)
  --double        compute and store the coordinates in double precision (.vtk and .vtp keep
                  them; PLY and OBJ always store float, and refuse coordinates beyond its range)
  --ascii         write .vtk and .ply files as text rather than binary
  --help          show this help

Exit status: 0 on success, 1 if reading, mapping or writing fails, 2 for bad options.
)";

enum class MeshFormat
{
  Unknown,
  LegacyVTK,
  VTP,
  PLY,
  OBJ,
  STL
};

MeshFormat FormatOf(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && slash > dot))
  {
    return MeshFormat::Unknown;
  }
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "vtk")
    return MeshFormat::LegacyVTK;
  if (ext == "vtp")
    return MeshFormat::VTP;
  if (ext == "ply")
    return MeshFormat::PLY;
  if (ext == "obj")
    return MeshFormat::OBJ;
  if (ext == "stl")
    return MeshFormat::STL;
  return MeshFormat::Unknown;
}

// Collects the error messages of the VTK objects it observes, so they are reported once, briefly.
class ErrorCollector
{
public:
  ErrorCollector()
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* self = static_cast<ErrorCollector*>(client);
      std::string text = call ? static_cast<const char*>(call) : "unknown error";
      // VTK prefixes "ERROR: In file, line N\nClass (address): "; keep only the message.
      const std::size_t start = text.find("): ");
      if (start != std::string::npos)
      {
        text = text.substr(start + 3);
      }
      while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
      {
        text.pop_back();
      }
      self->Messages.push_back(text);
    });
  }
  // Returns the observer's tag (to remove it from an object that outlives the collector).
  unsigned long Watch(vtkObject* object)
  {
    return object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
  bool Any() const { return !this->Messages.empty(); }
  std::string First() const { return this->Messages.empty() ? std::string() : this->Messages[0]; }

private:
  vtkNew<vtkCallbackCommand> Callback;
  std::vector<std::string> Messages;
};

struct UsageError
{
  std::string What;
};

// Parses exactly `count` comma-separated finite numbers.
std::vector<double> ParseNumbers(const std::string& option, const std::string& text, std::size_t count)
{
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ','))
  {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(value))
    {
      throw UsageError{ option + ": '" + item + "' is not a finite number" };
    }
    values.push_back(value);
  }
  if (!text.empty() && text.back() == ',')
  {
    throw UsageError{ option + ": trailing comma in '" + text + "'" };
  }
  if (values.size() != count)
  {
    throw UsageError{ option + " needs " + std::to_string(count) + " comma-separated numbers, got " +
      std::to_string(values.size()) + " in '" + text + "'" };
  }
  return values;
}

struct Options
{
  std::string In, Out;
  std::string Mapping = "plane"; // plane, cylinder or sphere
  std::string Frame = "auto";    // auto, bbox or a list of numbers
  std::string SRange, TRange;
  std::string Seams = "split", Poles = "split";
  bool Double = false, Ascii = false, Help = false;
};

Options ParseOptions(int argc, char* argv[])
{
  Options options;
  bool mappingGiven = false;
  auto value = [&](int& k) -> std::string {
    if (k + 1 >= argc)
    {
      throw UsageError{ std::string(argv[k]) + " needs a value" };
    }
    return argv[++k];
  };
  for (int k = 1; k < argc; ++k)
  {
    const std::string arg = argv[k];
    if (arg == "--help" || arg == "-h")
    {
      options.Help = true;
    }
    else if (arg == "--in")
    {
      options.In = value(k);
    }
    else if (arg == "--out")
    {
      options.Out = value(k);
    }
    else if (arg == "--plane" || arg == "--cylinder" || arg == "--sphere")
    {
      if (mappingGiven)
      {
        throw UsageError{ "give only one of --plane, --cylinder and --sphere" };
      }
      mappingGiven = true;
      options.Mapping = arg.substr(2);
      options.Frame = value(k);
    }
    else if (arg == "--s-range")
    {
      options.SRange = value(k);
    }
    else if (arg == "--t-range")
    {
      options.TRange = value(k);
    }
    else if (arg == "--seams")
    {
      options.Seams = value(k);
      if (options.Seams != "split" && options.Seams != "none")
      {
        throw UsageError{ "--seams takes split or none, not '" + options.Seams + "'" };
      }
    }
    else if (arg == "--poles")
    {
      options.Poles = value(k);
      if (options.Poles != "split" && options.Poles != "keep")
      {
        throw UsageError{ "--poles takes split or keep, not '" + options.Poles + "'" };
      }
    }
    else if (arg == "--double")
    {
      options.Double = true;
    }
    else if (arg == "--ascii")
    {
      options.Ascii = true;
    }
    else
    {
      throw UsageError{ "unknown option '" + arg + "'" };
    }
  }
  if (options.Help)
  {
    return options;
  }
  if (options.In.empty() || options.Out.empty())
  {
    throw UsageError{ "both --in and --out are required" };
  }
  const MeshFormat in = FormatOf(options.In), out = FormatOf(options.Out);
  if (in == MeshFormat::Unknown)
  {
    throw UsageError{ "unknown input extension in '" + options.In + "' (use .vtk, .vtp, .ply, .obj or .stl)" };
  }
  if (out == MeshFormat::Unknown || out == MeshFormat::STL)
  {
    throw UsageError{ "unknown output extension in '" + options.Out +
      "' (use .vtk, .vtp, .ply or .obj; STL cannot store texture coordinates)" };
  }
  if (options.Mapping != "plane" && (!options.SRange.empty() || !options.TRange.empty()))
  {
    throw UsageError{ "--s-range and --t-range apply to --plane only" };
  }
  return options;
}

// vtkOBJReader gives its cell arrays (MaterialIds, GroupIds) one value per face, though the
// points ('p') and lines ('l') it reads are cells too, numbered before the faces: such arrays
// are padded with -1 (no material, no group) for those cells, so that every cell has a value.
void PadOBJFaceArrays(vtkPolyData* mesh)
{
  if (!mesh)
  {
    return;
  }
  const vtkIdType cells = mesh->GetNumberOfCells(), faces = mesh->GetNumberOfPolys();
  const vtkIdType before = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines();
  if (before == 0 || faces + before != cells)
  {
    return;
  }
  vtkCellData* cellData = mesh->GetCellData();
  for (int a = 0; a < cellData->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* perFace = cellData->GetArray(a);
    if (!perFace || perFace->GetNumberOfTuples() != faces)
    {
      continue;
    }
    vtkSmartPointer<vtkDataArray> padded;
    padded.TakeReference(perFace->NewInstance());
    padded->SetName(perFace->GetName());
    padded->SetNumberOfComponents(perFace->GetNumberOfComponents());
    padded->SetNumberOfTuples(cells);
    for (int c = 0; c < padded->GetNumberOfComponents(); ++c)
    {
      padded->FillComponent(c, -1.0);
    }
    padded->InsertTuples(before, faces, 0, perFace);
    cellData->RemoveArray(a);
    cellData->AddArray(padded);
    --a; // the arrays after it moved down one
  }
}

vtkSmartPointer<vtkDataSet> ReadMesh(const std::string& path, ErrorCollector& errors)
{
  if (!std::ifstream(path).good())
  {
    throw std::runtime_error("cannot open input file '" + path + "'");
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  switch (FormatOf(path))
  {
    case MeshFormat::LegacyVTK:
    {
      auto r = vtkSmartPointer<vtkGenericDataObjectReader>::New();
      r->SetFileName(path.c_str());
      reader = r;
      break;
    }
    case MeshFormat::VTP:
    {
      auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      r->SetFileName(path.c_str());
      reader = r;
      break;
    }
    case MeshFormat::PLY:
    {
      if (!vtkPLYReader::CanReadFile(path.c_str()))
      {
        throw std::runtime_error("'" + path + "' is not a PLY file");
      }
      // VTK's reader aborts the process on a file cut short, values missing, faces naming
      // missing points and layouts it does not expect (TxkPLYCheck.h).
      const std::string damage = txkmap::CheckPLYFile(path);
      if (!damage.empty())
      {
        throw std::runtime_error("cannot read '" + path + "': " + damage);
      }
      auto r = vtkSmartPointer<vtkPLYReader>::New();
      r->SetFileName(path.c_str());
      reader = r;
      break;
    }
    case MeshFormat::OBJ:
    {
      auto r = vtkSmartPointer<vtkOBJReader>::New();
      r->SetFileName(path.c_str());
      reader = r;
      break;
    }
    case MeshFormat::STL:
    {
      auto r = vtkSmartPointer<vtkSTLReader>::New();
      r->SetFileName(path.c_str());
      reader = r;
      break;
    }
    case MeshFormat::Unknown:
      break;
  }
  errors.Watch(reader);
  // The legacy reader reports data cut short ("Error reading ascii data", a truncated file) as a
  // warning of no object, and keeps what it read: taken as a read error here.
  std::string shortData;
  vtkNew<vtkCallbackCommand> onWarning;
  onWarning->SetClientData(&shortData);
  onWarning->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    const std::string text = call ? static_cast<const char*>(call) : "";
    auto* first = static_cast<std::string*>(client);
    if (first->empty() && text.find("Error reading") != std::string::npos)
    {
      *first = text.substr(0, text.find_last_not_of(" \n") + 1);
    }
  });
  vtkOutputWindow* window = vtkOutputWindow::GetInstance();
  const unsigned long observer = window->AddObserver(vtkCommand::WarningEvent, onWarning);
  // The legacy reader hands the file to an inner reader of the data's type, whose errors (such
  // as "Error reading polygons": it then gives the points without their cells) reach only the
  // output window.
  const unsigned long innerErrors = errors.Watch(window);
  reader->Update();
  window->RemoveObserver(observer);
  window->RemoveObserver(innerErrors);
  vtkDataSet* mesh = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (errors.Any())
  {
    throw std::runtime_error("cannot read '" + path + "': " + errors.First());
  }
  if (!shortData.empty())
  {
    const std::size_t start = shortData.find("Error reading");
    throw std::runtime_error("cannot read '" + path + "' (truncated or corrupt?): " +
      shortData.substr(start));
  }
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("'" + path + "' holds no mesh points (unreadable or empty file)");
  }
  if (FormatOf(path) == MeshFormat::OBJ)
  {
    PadOBJFaceArrays(vtkPolyData::SafeDownCast(mesh));
  }
  return mesh;
}

vtkSmartPointer<vtkAlgorithm> MakeMapping(const Options& options)
{
  const bool automatic = options.Frame == "auto";
  const bool bbox = options.Frame == "bbox";
  if (options.Mapping == "plane")
  {
    auto map = vtkSmartPointer<vtkTxkTextureMapToPlane>::New();
    if (automatic)
    {
      map->SetPlaneModeToLeastSquares();
    }
    else if (bbox)
    {
      map->SetPlaneModeToBoundingBox();
    }
    else
    {
      const auto v = ParseNumbers("--plane", options.Frame, 9);
      map->SetOrigin(v[0], v[1], v[2]);
      map->SetAxisI(v[3], v[4], v[5]);
      map->SetAxisJ(v[6], v[7], v[8]);
    }
    if (!options.SRange.empty())
    {
      const auto r = ParseNumbers("--s-range", options.SRange, 2);
      map->SetSRange(r[0], r[1]);
    }
    if (!options.TRange.empty())
    {
      const auto r = ParseNumbers("--t-range", options.TRange, 2);
      map->SetTRange(r[0], r[1]);
    }
    map->SetOutputPrecision(options.Double ? vtkTxkTextureMapToPlane::DOUBLE_PRECISION
                                           : vtkTxkTextureMapToPlane::SINGLE_PRECISION);
    return map;
  }
  if (options.Mapping == "cylinder")
  {
    if (bbox)
    {
      throw UsageError{ "--cylinder takes auto or 10 numbers, not bbox" };
    }
    auto map = vtkSmartPointer<vtkTxkTextureMapToCylinder>::New();
    map->SetAutomaticFrame(automatic);
    if (!automatic)
    {
      const auto v = ParseNumbers("--cylinder", options.Frame, 10);
      map->SetBase(v[0], v[1], v[2]);
      map->SetAxis(v[3], v[4], v[5]);
      map->SetReferenceDirection(v[6], v[7], v[8]);
      map->SetHeight(v[9]);
    }
    map->SetSeamMode(options.Seams == "split" ? vtkTxkTextureMapToCylinder::SPLIT_SEAM
                                              : vtkTxkTextureMapToCylinder::NO_SPLIT);
    map->SetPoleMode(options.Poles == "split" ? vtkTxkTextureMapToCylinder::SPLIT_POLES
                                              : vtkTxkTextureMapToCylinder::KEEP_POLES);
    map->SetOutputPrecision(options.Double ? vtkTxkTextureMapToCylinder::DOUBLE_PRECISION
                                           : vtkTxkTextureMapToCylinder::SINGLE_PRECISION);
    return map;
  }
  if (options.Mapping == "sphere")
  {
    auto map = vtkSmartPointer<vtkTxkTextureMapToSphere>::New();
    if (automatic || bbox)
    {
      map->SetAutomaticCenter(automatic ? vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID
                                        : vtkTxkTextureMapToSphere::BOUNDING_BOX);
    }
    else
    {
      const auto v = ParseNumbers("--sphere", options.Frame, 9);
      map->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
      map->SetCenter(v[0], v[1], v[2]);
      map->SetPolarAxis(v[3], v[4], v[5]);
      map->SetReferenceDirection(v[6], v[7], v[8]);
    }
    map->SetSeamMode(options.Seams == "split" ? vtkTxkTextureMapToSphere::SPLIT_SEAM
                                              : vtkTxkTextureMapToSphere::NO_SPLIT);
    map->SetPoleMode(options.Poles == "split" ? vtkTxkTextureMapToSphere::SPLIT_POLES
                                              : vtkTxkTextureMapToSphere::KEEP_POLES);
    map->SetOutputPrecision(options.Double ? vtkTxkTextureMapToSphere::DOUBLE_PRECISION
                                           : vtkTxkTextureMapToSphere::SINGLE_PRECISION);
    return map;
  }
  throw UsageError{ "unknown mapping --" + options.Mapping };
}

// mesh itself when it is a vtkPolyData, else its surface: what the polydata formats store.
vtkSmartPointer<vtkPolyData> AsPolyData(vtkDataSet* mesh)
{
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(mesh);
  if (!surface)
  {
    vtkNew<vtkGeometryFilter> geometry;
    geometry->SetInputData(mesh);
    geometry->Update();
    surface = geometry->GetOutput();
  }
  return surface;
}

// PLY and OBJ (format) need a vtkPolyData whose texture coordinates are float. Coordinates that
// narrowing to float makes infinite are refused: those files would hold Infinity.
vtkSmartPointer<vtkPolyData> AsPolyDataWithFloatTCoords(vtkDataSet* mesh, const char* format)
{
  vtkSmartPointer<vtkPolyData> surface = AsPolyData(mesh);
  vtkDataArray* tcoords = surface->GetPointData()->GetTCoords();
  if (tcoords && !vtkFloatArray::SafeDownCast(tcoords))
  {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->ShallowCopy(surface);
    vtkNew<vtkFloatArray> single;
    single->DeepCopy(tcoords);
    single->SetName(tcoords->GetName());
    const int components = single->GetNumberOfComponents();
    for (vtkIdType i = 0; i < single->GetNumberOfValues(); ++i)
    {
      if (!std::isfinite(single->GetValue(i)) &&
        std::isfinite(tcoords->GetComponent(i / components, static_cast<int>(i % components))))
      {
        std::ostringstream message;
        message << "the texture coordinates of point " << i / components << " ("
                << tcoords->GetComponent(i / components, 0) << ", "
                << tcoords->GetComponent(i / components, 1) << ") are beyond the float range, in "
                << "which " << format << " files store them: nothing is written (map to a "
                << "smaller range, or write .vtk or .vtp, which keep double coordinates)";
        throw std::runtime_error(message.str());
      }
    }
    copy->GetPointData()->SetTCoords(single);
    surface = copy;
  }
  return surface;
}

// Writes mesh as the extension of the output path says; returns the dataset the file holds (the
// surface of a non-polydata mesh in the polydata formats), for the report.
vtkSmartPointer<vtkDataSet> WriteMesh(vtkDataSet* mesh, const Options& options, ErrorCollector& errors)
{
  const std::string& path = options.Out;
  int ok = 0;
  vtkSmartPointer<vtkDataSet> written = mesh;
  switch (FormatOf(path))
  {
    case MeshFormat::LegacyVTK:
    {
      // vtkGenericDataObjectWriter passes on none of its inner writer's errors (a file it cannot
      // open is only printed, and Write succeeds): it writes to a string, and the file is written
      // and checked here.
      vtkNew<vtkGenericDataObjectWriter> w;
      errors.Watch(w);
      w->SetInputData(mesh);
      w->WriteToOutputStringOn();
      if (options.Ascii)
        w->SetFileTypeToASCII();
      else
        w->SetFileTypeToBinary();
      ok = w->Write();
      if (ok && !errors.Any())
      {
        std::ofstream file(path, std::ios::binary);
        if (!file)
        {
          throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
        }
        file.write(w->GetOutputString(), w->GetOutputStringLength());
        file.close();
        if (!file)
        {
          throw std::runtime_error("cannot write '" + path + "': writing the file failed");
        }
      }
      break;
    }
    case MeshFormat::VTP:
    {
      vtkSmartPointer<vtkPolyData> surface = AsPolyData(mesh);
      written = surface;
      vtkNew<vtkXMLPolyDataWriter> w;
      errors.Watch(w);
      w->SetInputData(surface);
      w->SetFileName(path.c_str());
      ok = w->Write();
      break;
    }
    case MeshFormat::PLY:
    {
      vtkSmartPointer<vtkPolyData> surface = AsPolyDataWithFloatTCoords(mesh, "PLY");
      written = surface;
      vtkNew<vtkPLYWriter> w;
      errors.Watch(w);
      w->SetInputData(surface);
      w->SetFileName(path.c_str());
      w->SetTextureCoordinatesNameToUV();
      if (options.Ascii)
        w->SetFileTypeToASCII();
      else
        w->SetFileTypeToBinary();
      ok = w->Write();
      break;
    }
    case MeshFormat::OBJ:
    {
      vtkSmartPointer<vtkPolyData> surface = AsPolyDataWithFloatTCoords(mesh, "OBJ");
      written = surface;
      vtkNew<vtkOBJWriter> w;
      errors.Watch(w);
      w->SetInputData(surface);
      w->SetFileName(path.c_str());
      ok = w->Write();
      break;
    }
    default:
      break;
  }
  if (!ok || errors.Any())
  {
    throw std::runtime_error("cannot write '" + path + "'" + (errors.Any() ? ": " + errors.First() : ""));
  }
  return written;
}

} // namespace

int main(int argc, char* argv[])
{
  Options options;
  try
  {
    options = ParseOptions(argc, argv);
    if (options.Help)
    {
      std::cout << Usage;
      return EXIT_SUCCESS;
    }
    // Build the mapping first: bad numbers are usage errors, found before any file is read.
    vtkSmartPointer<vtkAlgorithm> mapping = MakeMapping(options);

    ErrorCollector readErrors;
    vtkSmartPointer<vtkDataSet> mesh = ReadMesh(options.In, readErrors);

    ErrorCollector mapErrors;
    mapErrors.Watch(mapping);
    mapping->SetInputDataObject(0, mesh);
    mapping->Update();
    vtkDataSet* mapped = vtkDataSet::SafeDownCast(mapping->GetOutputDataObject(0));
    if (mapErrors.Any() || !mapped || !mapped->GetPointData()->GetTCoords())
    {
      throw std::runtime_error(
        "the mapping failed: " + (mapErrors.Any() ? mapErrors.First() : std::string("no output")));
    }

    ErrorCollector writeErrors;
    vtkSmartPointer<vtkDataSet> written = WriteMesh(mapped, options, writeErrors);
    std::cout << "txk-map: wrote " << written->GetNumberOfPoints() << " points and "
              << written->GetNumberOfCells() << " cells with texture coordinates to " << options.Out
              << '\n';
    return EXIT_SUCCESS;
  }
  catch (const UsageError& error)
  {
    std::cerr << "txk-map: " << error.What << "\nRun 'txk-map --help' for the options.\n";
    return 2;
  }
  catch (const std::exception& error)
  {
    std::cerr << "txk-map: " << error.what() << '\n';
    return EXIT_FAILURE;
  }
}

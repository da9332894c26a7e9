// txk-map end to end: map the assimp sample models, read the files back with VTK's readers and
// check that the texture coordinates survived the format; bad command lines fail cleanly.
#include "vtkTxkTextureMapToCylinder.h"
#include "vtkTxkTextureMapToPlane.h"
#include "vtkTxkTextureMapToSphere.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace
{

const std::string Models = TEXKIT_ASSIMP_MODELS;
const std::string Temp = TEXKIT_TEST_TEMP_DIR;

// Exit status of txk-map run with the given arguments (its output goes to a log file).
int RunTxkMap(const std::string& arguments, const std::string& log)
{
  const std::string command =
    std::string("\"") + TXK_MAP_EXECUTABLE + "\" " + arguments + " > \"" + Temp + "/" + log + "\" 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A file's bytes ("" when it cannot be read).
std::string FileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string ReadLog(const std::string& log)
{
  return FileBytes(Temp + "/" + log);
}

template <typename Reader>
vtkSmartPointer<vtkPolyData> ReadPolyData(const std::string& path)
{
  vtkNew<Reader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutputDataObject(0));
  return mesh;
}

// The plane frame txk-map chooses for `mode` on a mesh, found by running the filter directly.
struct Frame
{
  double O[3], I[3], J[3];
};

Frame FitPlane(vtkPolyData* mesh, int mode)
{
  vtkNew<vtkTxkTextureMapToPlane> map;
  map->SetInputData(mesh);
  map->SetPlaneMode(mode);
  map->Update();
  Frame frame;
  map->GetComputedOrigin(frame.O);
  map->GetComputedAxisI(frame.I);
  map->GetComputedAxisJ(frame.J);
  return frame;
}

// Every read-back point's (u, v) must be what the frame gives at that point's position:
// the coordinates belong to the right points, not merely exist.
void ExpectTCoordsOfFrame(vtkPolyData* written, const Frame& frame, double tolerance,
  const double sRange[2] = nullptr)
{
  vtkDataArray* tc = written->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr) << "the texture coordinates were lost";
  ASSERT_EQ(tc->GetNumberOfComponents(), 2);
  ASSERT_EQ(tc->GetNumberOfTuples(), written->GetNumberOfPoints());
  ASSERT_GT(written->GetNumberOfPoints(), 0);
  vtkNew<vtkTxkTextureMapToPlane> reference;
  reference->SetInputData(written);
  reference->SetOrigin(frame.O);
  reference->SetAxisI(frame.I);
  reference->SetAxisJ(frame.J);
  if (sRange)
  {
    reference->SetSRange(sRange[0], sRange[1]);
  }
  reference->SetOutputPrecision(vtkTxkTextureMapToPlane::DOUBLE_PRECISION);
  reference->Update();
  vtkDataArray* expected = reference->GetOutput()->GetPointData()->GetTCoords();
  ASSERT_NE(expected, nullptr);
  for (vtkIdType id = 0; id < tc->GetNumberOfTuples(); ++id)
  {
    ASSERT_NEAR(tc->GetComponent(id, 0), expected->GetComponent(id, 0), tolerance) << "point " << id;
    ASSERT_NEAR(tc->GetComponent(id, 1), expected->GetComponent(id, 1), tolerance) << "point " << id;
  }
}

void ExpectSpansUnitSquare(vtkDataArray* tc, double tolerance)
{
  for (int c = 0; c < 2; ++c)
  {
    double range[2];
    tc->GetRange(range, c);
    EXPECT_NEAR(range[0], 0.0, tolerance);
    EXPECT_NEAR(range[1], 1.0, tolerance);
  }
}

TEST(TxkMap, LeastSquaresPlaneOfAPlyModelSurvivesOBJ)
{
  const std::string in = Models + "/PLY/Wuson.ply", out = Temp + "/wuson-auto.obj";
  ASSERT_EQ(RunTxkMap("--plane auto --in \"" + in + "\" --out \"" + out + "\"", "wuson-auto.log"), 0)
    << ReadLog("wuson-auto.log");
  auto original = ReadPolyData<vtkPLYReader>(in);
  auto written = ReadPolyData<vtkOBJReader>(out);
  ExpectTCoordsOfFrame(written, FitPlane(original, vtkTxkTextureMapToPlane::LEAST_SQUARES), 1e-5);
  ExpectSpansUnitSquare(written->GetPointData()->GetTCoords(), 1e-5);
}

TEST(TxkMap, BoundingBoxPlaneOfAnSTLModelSurvivesPLY)
{
  const std::string in = Models + "/STL/Spider_ascii.stl";
  for (const std::string ascii : { "", " --ascii" })
  {
    const std::string out = Temp + "/spider-bbox" + (ascii.empty() ? "" : "-ascii") + ".ply";
    ASSERT_EQ(RunTxkMap("--in \"" + in + "\" --out \"" + out + "\" --plane bbox" + ascii,
                "spider-bbox.log"),
      0)
      << ReadLog("spider-bbox.log");
    auto original = ReadPolyData<vtkSTLReader>(in);
    auto written = ReadPolyData<vtkPLYReader>(out);
    EXPECT_EQ(written->GetNumberOfPoints(), original->GetNumberOfPoints());
    ExpectTCoordsOfFrame(written, FitPlane(original, vtkTxkTextureMapToPlane::BOUNDING_BOX), 1e-5);
    ExpectSpansUnitSquare(written->GetPointData()->GetTCoords(), 1e-5);
  }
}

TEST(TxkMap, ExplicitPlaneWithRangeSurvivesVTP)
{
  const std::string in = Models + "/OBJ/spider.obj", out = Temp + "/spider-explicit.vtp";
  ASSERT_EQ(RunTxkMap("--in \"" + in + "\" --out \"" + out +
                "\" --plane 1,2,3,10,0,0,0,0,-20 --s-range -0.5,0.5",
              "spider-explicit.log"),
    0)
    << ReadLog("spider-explicit.log");
  auto written = ReadPolyData<vtkXMLPolyDataReader>(out);
  const Frame frame{ { 1, 2, 3 }, { 10, 0, 0 }, { 0, 0, -20 } };
  const double sRange[2] = { -0.5, 0.5 };
  ExpectTCoordsOfFrame(written, frame, 1e-6, sRange);
}

TEST(TxkMap, DoublePrecisionSurvivesLegacyVTK)
{
  const std::string in = Models + "/PLY/Wuson.ply", out = Temp + "/wuson-double.vtk";
  ASSERT_EQ(RunTxkMap("--in \"" + in + "\" --out \"" + out + "\" --double --plane auto",
              "wuson-double.log"),
    0)
    << ReadLog("wuson-double.log");
  vtkNew<vtkGenericDataObjectReader> reader;
  reader->SetFileName(out.c_str());
  reader->Update();
  vtkPolyData* written = reader->GetPolyDataOutput();
  ASSERT_NE(written, nullptr);
  EXPECT_NE(vtkDoubleArray::SafeDownCast(written->GetPointData()->GetTCoords()), nullptr);
  auto original = ReadPolyData<vtkPLYReader>(in);
  ExpectTCoordsOfFrame(written, FitPlane(original, vtkTxkTextureMapToPlane::LEAST_SQUARES), 1e-12);
}

// The written file against the filter run here with the same settings, point by point. Seam
// splitting may leave original points that no face uses any more: OBJ readers cannot give those a
// texture coordinate (vtkOBJReader writes -1), so only points some cell uses are compared.
void ExpectSameTCoordsOnUsedPoints(vtkPolyData* written, vtkDataSet* direct, const std::string& what)
{
  ASSERT_EQ(written->GetNumberOfPoints(), direct->GetNumberOfPoints()) << what;
  vtkDataArray* got = written->GetPointData()->GetTCoords();
  vtkDataArray* expected = direct->GetPointData()->GetTCoords();
  ASSERT_NE(got, nullptr) << what;
  ASSERT_NE(expected, nullptr) << what;
  std::vector<bool> used(static_cast<std::size_t>(written->GetNumberOfPoints()), false);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < written->GetNumberOfCells(); ++c)
  {
    written->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      used[ids->GetId(k)] = true;
    }
  }
  vtkIdType compared = 0;
  for (vtkIdType id = 0; id < written->GetNumberOfPoints(); ++id)
  {
    if (!used[id])
    {
      continue;
    }
    ++compared;
    double p[3], q[3];
    written->GetPoint(id, p);
    direct->GetPoint(id, q);
    ASSERT_NEAR(vtkMath::Distance2BetweenPoints(p, q), 0.0, 1e-10) << what << ": point " << id;
    ASSERT_NEAR(got->GetComponent(id, 0), expected->GetComponent(id, 0), 1e-5) << what << ": " << id;
    ASSERT_NEAR(got->GetComponent(id, 1), expected->GetComponent(id, 1), 1e-5) << what << ": " << id;
  }
  EXPECT_GT(compared, written->GetNumberOfPoints() * 9 / 10) << what;
}

TEST(TxkMap, CylinderAndSphereCoordinatesSurviveOBJAndPLY)
{
  const std::string in = Models + "/PLY/Wuson.ply";
  auto original = ReadPolyData<vtkPLYReader>(in);
  struct Case
  {
    std::string Options;
    vtkSmartPointer<vtkAlgorithm> Filter;
  };
  std::vector<Case> cases;
  {
    vtkNew<vtkTxkTextureMapToCylinder> cylinder; // defaults: automatic frame, split seams
    cases.push_back({ "--cylinder auto", cylinder.Get() });
  }
  {
    vtkNew<vtkTxkTextureMapToCylinder> cylinder;
    cylinder->AutomaticFrameOff();
    cylinder->SetBase(0.0, -1.0, 0.0);
    cylinder->SetAxis(0.0, 1.0, 0.0);
    cylinder->SetReferenceDirection(0.0, 0.0, 1.0);
    cylinder->SetHeight(2.0);
    cylinder->SetSeamMode(vtkTxkTextureMapToCylinder::NO_SPLIT);
    cases.push_back({ "--cylinder 0,-1,0,0,1,0,0,0,1,2 --seams none", cylinder.Get() });
  }
  {
    vtkNew<vtkTxkTextureMapToSphere> sphere;
    sphere->SetAutomaticCenter(vtkTxkTextureMapToSphere::AREA_WEIGHTED_CENTROID);
    cases.push_back({ "--sphere auto", sphere.Get() });
  }
  {
    vtkNew<vtkTxkTextureMapToSphere> sphere;
    sphere->SetAutomaticCenter(vtkTxkTextureMapToSphere::BOUNDING_BOX);
    sphere->SetPoleMode(vtkTxkTextureMapToSphere::KEEP_POLES);
    cases.push_back({ "--sphere bbox --poles keep", sphere.Get() });
  }
  {
    vtkNew<vtkTxkTextureMapToSphere> sphere;
    sphere->SetAutomaticCenter(vtkTxkTextureMapToSphere::OFF);
    sphere->SetCenter(0.0, 0.0, 0.0);
    sphere->SetPolarAxis(0.0, 1.0, 0.0);
    sphere->SetReferenceDirection(1.0, 0.0, 0.0);
    cases.push_back({ "--sphere 0,0,0,0,1,0,1,0,0", sphere.Get() });
  }
  for (const Case& c : cases)
  {
    c.Filter->SetInputDataObject(0, original);
    c.Filter->Update();
    vtkDataSet* direct = vtkDataSet::SafeDownCast(c.Filter->GetOutputDataObject(0));
    ASSERT_NE(direct, nullptr);
    for (const std::string extension : { ".obj", ".ply" })
    {
      const std::string out = Temp + "/wuson-axis" + extension;
      ASSERT_EQ(RunTxkMap(c.Options + " --in \"" + in + "\" --out \"" + out + "\"", "wuson-axis.log"), 0)
        << c.Options << '\n'
        << ReadLog("wuson-axis.log");
      auto written = extension == ".obj" ? ReadPolyData<vtkOBJReader>(out) : ReadPolyData<vtkPLYReader>(out);
      ExpectSameTCoordsOnUsedPoints(written, direct, c.Options + " " + extension);
    }
  }
}

// An unstructured grid written as PLY is its surface: the message counts what the file holds.
TEST(TxkMap, ReportsThePointsAndCellsItWrote)
{
  // A 2 x 2 x 2 block of hexahedra: 27 points and 8 cells; its surface has 26 points, 24 quads.
  vtkNew<vtkUnstructuredGrid> block;
  vtkNew<vtkPoints> points;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        points->InsertNextPoint(i, j, k);
  block->SetPoints(points);
  auto id = [](int i, int j, int k) { return static_cast<vtkIdType>(i + 3 * j + 9 * k); };
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i)
      {
        const vtkIdType hex[8] = { id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1) };
        block->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
      }
  const std::string in = Temp + "/block.vtk";
  vtkNew<vtkUnstructuredGridWriter> writer;
  writer->SetInputData(block);
  writer->SetFileName(in.c_str());
  ASSERT_EQ(writer->Write(), 1);
  for (const std::string extension : { ".ply", ".vtk" })
  {
    const std::string out = Temp + "/block-mapped" + extension;
    ASSERT_EQ(RunTxkMap("--plane bbox --in \"" + in + "\" --out \"" + out + "\"", "block.log"), 0)
      << ReadLog("block.log");
    vtkSmartPointer<vtkDataSet> written;
    if (extension == ".ply")
    {
      written = ReadPolyData<vtkPLYReader>(out);
    }
    else
    {
      vtkNew<vtkGenericDataObjectReader> reader;
      reader->SetFileName(out.c_str());
      reader->Update();
      written = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
    }
    ASSERT_NE(written, nullptr);
    EXPECT_EQ(written->GetNumberOfPoints(), extension == ".ply" ? 26 : 27);
    const std::string expected = "wrote " + std::to_string(written->GetNumberOfPoints()) +
      " points and " + std::to_string(written->GetNumberOfCells()) + " cells";
    EXPECT_NE(ReadLog("block.log").find(expected), std::string::npos)
      << expected << '\n' << ReadLog("block.log");
  }
}

// vtkOBJReader gives MaterialIds and GroupIds one value per face, though points and lines are
// cells too (the mapping refused such a mesh: "has 3 tuples for 6 cells"): txk-map pads them
// with -1 for the points and lines, which VTK numbers first.
TEST(TxkMap, OBJFacesAmongPointsAndLinesKeepTheirMaterials)
{
  const std::string in = Temp + "/faces-points-lines.obj", out = Temp + "/faces-points-lines.vtp";
  std::ofstream(in) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl a\nf 1 2 3\nusemtl b\n"
                       "l 3 4\nf 2 4 3\nusemtl c\np 1\nf 1 3 4\nl 1 2\n";
  ASSERT_EQ(RunTxkMap("--in \"" + in + "\" --out \"" + out + "\"", "obj-lines.log"), 0)
    << ReadLog("obj-lines.log");
  auto written = ReadPolyData<vtkXMLPolyDataReader>(out);
  ASSERT_EQ(written->GetNumberOfCells(), 6);
  ASSERT_EQ(written->GetNumberOfPolys(), 3);
  auto direct = ReadPolyData<vtkOBJReader>(in);
  vtkDataArray* perFace = direct->GetCellData()->GetArray("MaterialIds");
  vtkDataArray* padded = written->GetCellData()->GetArray("MaterialIds");
  ASSERT_NE(perFace, nullptr);
  ASSERT_NE(padded, nullptr);
  ASSERT_EQ(perFace->GetNumberOfTuples(), 3);
  ASSERT_EQ(padded->GetNumberOfTuples(), 6);
  for (vtkIdType c = 0; c < 3; ++c)
  {
    EXPECT_EQ(padded->GetComponent(c, 0), -1.0) << "point or line cell " << c;
    EXPECT_EQ(padded->GetComponent(3 + c, 0), perFace->GetComponent(c, 0)) << "face " << c;
  }
  EXPECT_NE(perFace->GetComponent(0, 0), perFace->GetComponent(2, 0)); // the faces' materials differ
  ASSERT_NE(written->GetCellData()->GetArray("GroupIds"), nullptr);
  EXPECT_EQ(written->GetCellData()->GetArray("GroupIds")->GetNumberOfTuples(), 6);
}

// ---- bad command lines and files ----

// Returns what txk-map printed.
std::string ExpectFailure(const std::string& arguments, int status, const std::string& wordInMessage)
{
  // One log per test: ctest runs the failure tests in parallel.
  const std::string logName =
    std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".log";
  const int got = RunTxkMap(arguments, logName);
  const std::string log = ReadLog(logName);
  EXPECT_EQ(got, status) << arguments << '\n' << log;
  EXPECT_NE(log.find(wordInMessage), std::string::npos) << arguments << '\n' << log;
  return log;
}

TEST(TxkMapFailures, ReportsBadOptionsWithStatus2)
{
  const std::string in = " --in \"" + Models + "/PLY/Wuson.ply\"";
  ExpectFailure(in + " --out " + Temp + "/x.xyz", 2, "unknown output extension");
  ExpectFailure(in + " --out " + Temp + "/x.stl", 2, "STL cannot store");
  ExpectFailure(" --in mesh.dae --out " + Temp + "/x.obj", 2, "unknown input extension");
  ExpectFailure(in, 2, "--out are required");
  ExpectFailure(in + " --out " + Temp + "/x.obj --frobnicate", 2, "unknown option");
  ExpectFailure(in + " --out " + Temp + "/x.obj --plane 1,2,3", 2, "needs 9");
  ExpectFailure(in + " --out " + Temp + "/x.obj --plane 0,0,0,1,0,0,0,x,0", 2, "not a finite number");
  ExpectFailure(in + " --out " + Temp + "/x.obj --s-range 0", 2, "needs 2");
  ExpectFailure(in + " --out " + Temp + "/x.obj --seams sometimes", 2, "split or none");
  ExpectFailure(in + " --out " + Temp + "/x.obj --plane auto --plane bbox", 2, "only one");
  ExpectFailure(in + " --out " + Temp + "/x.obj --plane", 2, "needs a value");
}

TEST(TxkMapFailures, ReportsUnreadableInputAndFailedMappingsWithStatus1)
{
  const std::string out = " --out \"" + Temp + "/unreadable-input.obj\"";
  ExpectFailure("--in \"" + Temp + "/does-not-exist.ply\"" + out, 1, "cannot open");
  {
    std::ofstream fake(Temp + "/not-a-mesh.ply");
    fake << "this is not a PLY file\n";
  }
  ExpectFailure("--in \"" + Temp + "/not-a-mesh.ply\"" + out, 1, "not a PLY file");
  {
    std::ofstream fake(Temp + "/not-a-mesh.vtp");
    fake << "<VTKFile broken";
  }
  ExpectFailure("--in \"" + Temp + "/not-a-mesh.vtp\"" + out, 1, "not-a-mesh.vtp");
  ExpectFailure("--in \"" + Models + "/PLY/Wuson.ply\"" + out + " --plane 0,0,0,1,0,0,2,0,0", 1,
    "colinear");
  ExpectFailure("--in \"" + Models + "/PLY/Wuson.ply\"" + out + " --t-range 3,3", 1, "TRange");
  for (const std::string extension : { ".obj", ".ply", ".vtp", ".vtk" })
  {
    const std::string arguments =
      "--in \"" + Models + "/PLY/Wuson.ply\" --out \"" + Temp + "/no/such/dir/x" + extension + "\"";
    EXPECT_EQ(ExpectFailure(arguments, 1, "cannot write").find("wrote"), std::string::npos)
      << extension;
  }
}

// A legacy .vtk file cut short: VTK's reader only warns and keeps what it read (11,344 points
// and no cells of the Wuson), which was mapped and written with exit status 0.
TEST(TxkMapFailures, RefusesATruncatedLegacyFile)
{
  const std::string full = Temp + "/whole.vtk", cut = Temp + "/truncated.vtk";
  ASSERT_EQ(RunTxkMap("--in \"" + Models + "/PLY/Wuson.ply\" --out \"" + full + "\" --ascii",
              "truncated-source.log"),
    0)
    << ReadLog("truncated-source.log");
  {
    const std::string bytes = FileBytes(full);
    ASSERT_GT(bytes.size(), 3000u);
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, 3000);
  }
  const std::string log =
    ExpectFailure("--in \"" + cut + "\" --out \"" + Temp + "/from-truncated.vtp\"", 1, "truncated");
  EXPECT_EQ(log.find("wrote"), std::string::npos) << log;
}

// The legacy reader hands a file to an inner reader of its data's type, whose errors reach only
// the output window: a binary file with bytes missing in its cells ("Error reading polygons")
// was written out as its points without cells, with exit status 0 (found by damaged copies).
TEST(TxkMapFailures, RefusesALegacyFileWhoseCellsCannotBeRead)
{
  const std::string full = Temp + "/whole-binary.vtk", damaged = Temp + "/cells-damaged.vtk";
  ASSERT_EQ(RunTxkMap("--in \"" + Models + "/PLY/Wuson.ply\" --out \"" + full + "\"",
              "cells-damaged-source.log"),
    0)
    << ReadLog("cells-damaged-source.log");
  {
    std::string bytes = FileBytes(full);
    const std::size_t connectivity = bytes.find("CONNECTIVITY");
    ASSERT_NE(connectivity, std::string::npos);
    ASSERT_GT(connectivity, 500u);
    // 400 bytes of the cell offsets before the connectivity's keyword dropped.
    bytes.erase(connectivity - 450, 400);
    std::ofstream(damaged, std::ios::binary) << bytes;
  }
  const std::string log = ExpectFailure(
    "--in \"" + damaged + "\" --out \"" + Temp + "/from-cells-damaged.vtp\"", 1, "Error reading");
  EXPECT_EQ(log.find("wrote"), std::string::npos) << log;
}

// VTK 9.2's PLY reader aborts the process on PLY files cut short or with values missing (an
// assertion for ASCII, a double free for binary), and crashes or misreads the faces on layouts
// it assumes without checking: txk-map checks the file against its header and those
// assumptions first, with exit status 1 and a message naming the element.
TEST(TxkMapFailures, RefusesPLYFilesCutShortOrWithValuesMissing)
{
  const std::string ascii = FileBytes(Models + "/PLY/Wuson.ply");
  const std::string binaryPath = Temp + "/wuson-binary.ply";
  ASSERT_EQ(RunTxkMap("--in \"" + Models + "/PLY/Wuson.ply\" --out \"" + binaryPath + "\"",
              "ply-binary-source.log"),
    0)
    << ReadLog("ply-binary-source.log");
  const std::string binary = FileBytes(binaryPath);
  const std::size_t binaryData = binary.find("end_header\n") + 11;
  ASSERT_GT(binary.size(), binaryData + 1000);
  const std::size_t asciiCut = ascii.rfind('\n', 600000) + 1; // after a whole vertex line
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\n";
  const std::string triangle = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  const std::string face = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  struct Case
  {
    const char* Name;
    std::string Bytes;
    const char* Message;
  };
  const Case cases[] = {
    { "ascii-cut-between-lines", ascii.substr(0, asciiCut), "ends at line" },
    { "ascii-cut-inside-a-line", ascii.substr(0, 600000), "does not end with a newline" },
    { "binary-cut-in-vertices", binary.substr(0, binaryData + 1000), "in element 'vertex'" },
    { "binary-cut-in-faces", binary.substr(0, binary.size() - 7), "in element 'face'" },
    { "list-count-missing", FileBytes(Models + "/PLY/issue623.ply"), "fewer than its properties need" },
    { "blank-data-line", header + face + "0 0 0\n\n1 0 0\n0 1 0\n3 0 1 2\n", "has 0 values" },
    { "unknown-type", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\n" + triangle,
      "unknown value type 'float128'" },
    { "property-before-element", "ply\nformat ascii 1.0\nproperty float x\n" + header + face + triangle,
      "before any element" },
    { "count-not-a-number", "ply\nformat ascii 1.0\nelement vertex lots\n" + triangle,
      "a name and a count" },
    { "no-end-header", header, "no end_header" },
    // What VTK's reader assumes of the layout (it crashed or misread the faces on each).
    { "vertex-without-y",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float z\n" + face +
        "0 0\n1 0\n0 1\n3 0 1 2\n",
      "no property 'y'" },
    { "faces-before-vertices",
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n" +
        header.substr(std::string("ply\nformat ascii 1.0\n").size()) + "end_header\n3 0 1 2\n0 0 0\n1 0 0\n0 1 0\n",
      "face element comes before the vertex element" },
    { "edges-before-faces",
      header + "element edge 1\nproperty int vertex1\nproperty int vertex2\n" + face +
        "0 0 0\n1 0 0\n0 1 0\n0 1\n3 0 1 2\n",
      "does not skip its data" },
    { "normal-as-a-list", header + "property list uchar float nx\n" + face +
        "0 0 0 1 1\n1 0 0 1 1\n0 1 0 1 1\n3 0 1 2\n", "'nx' of element 'vertex' is a list" },
    { "face-of-300-points", header + face + "0 0 0\n1 0 0\n0 1 0\n300" + [] {
        std::string indices;
        for (int k = 0; k < 300; ++k)
        {
          indices += k % 2 ? " 1" : " 0";
        }
        return indices + "\n";
      }(), "keeps 255 at most" },
    { "index-out-of-range", header + face + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
      "names point 7, but there are 3" },
    { "binary-index-out-of-range", [] {
        std::string bytes = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n";
        const float xyz[9] = { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
        bytes.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
        const std::int32_t indices[3] = { 0, 1, -2 };
        bytes += '\3';
        bytes.append(reinterpret_cast<const char*>(indices), sizeof indices);
        return bytes;
      }(), "names point -2, but there are 3" },
    { "no-final-newline", header + face + triangle.substr(0, triangle.size() - 1),
      "does not end with a newline" },
    { "nul-inside-a-line", header + face + std::string("0 0 0\n1 0\0 0\n0 1 0\n3 0 1 2\n", 27),
      "fewer than its properties need" },
  };
  for (const Case& c : cases)
  {
    const std::string path = Temp + "/" + c.Name + ".ply";
    std::ofstream(path, std::ios::binary) << c.Bytes;
    const std::string log = ExpectFailure(
      "--in \"" + path + "\" --out \"" + Temp + "/from-" + c.Name + ".vtp\"", 1, c.Message);
    EXPECT_EQ(log.find("wrote"), std::string::npos) << c.Name << '\n' << log;
  }
  // The same header and data, whole, are read; and with a float list count, which VTK reads.
  const std::string floatCount =
    "element face 1\nproperty list float int vertex_indices\nend_header\n";
  for (const std::string& faces : { face, floatCount })
  {
    const std::string whole = Temp + "/whole-triangle.ply";
    std::ofstream(whole, std::ios::binary) << header + faces + triangle;
    EXPECT_EQ(RunTxkMap("--in \"" + whole + "\" --out \"" + Temp + "/whole-triangle.vtp\"",
                "ply-whole.log"),
      0)
      << faces << ReadLog("ply-whole.log");
  }
}

// Randomly damaged copies of the assimp cube PLYs (ASCII, binary, with uv): cut, bytes changed,
// lines dropped or repeated, header counts and types changed. txk-map reads or refuses each
// (status 0 or 1), never crashes: with a check of the sizes alone, 11 of these 72 copies
// crashed VTK's reader. The seed is fixed, so the copies are the same in every run.
TEST(TxkMapFailures, DamagedPLYFilesAreReadOrRefusedNeverCrashIt)
{
  std::mt19937 random(20261225);
  auto below = [&random](std::size_t n) {
    return static_cast<std::size_t>(std::uniform_int_distribution<std::size_t>(0, n - 1)(random));
  };
  auto splitLines = [](const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    {
      lines.push_back(text.substr(start, end - start));
    }
    lines.push_back(text.substr(start));
    return lines;
  };
  auto joinLines = [](const std::vector<std::string>& lines) {
    std::string text;
    for (std::size_t i = 0; i < lines.size(); ++i)
    {
      text += (i ? "\n" : "") + lines[i];
    }
    return text;
  };
  const char* const numbers[] = { "0", "1", "2", "255", "256", "65536", "2147483647", "2147483648",
    "-1", "99999999999" };
  const char* const types[] = { "float", "uchar", "int", "uint", "double", "char", "short", "int8",
    "float64", "float128" };
  int crashes = 0, runs = 0;
  for (const char* name : { "cube.ply", "cube_binary.ply", "cube_uv.ply" })
  {
    const std::string original = FileBytes(Models + "/PLY/" + name);
    const std::size_t headerEnd = original.find("end_header\n") + 11;
    ASSERT_GT(headerEnd, 11u) << name;
    for (int copy = 0; copy < 24; ++copy, ++runs)
    {
      std::string damaged = original;
      switch (copy % 6)
      {
        case 0: // cut anywhere
          damaged.resize(below(damaged.size()));
          break;
        case 1: // change bytes anywhere
          for (int k = 0; k < 1 + static_cast<int>(below(8)); ++k)
          {
            damaged[below(damaged.size())] = static_cast<char>(below(256));
          }
          break;
        case 2: // drop a line
        case 3: // repeat a line
        {
          std::vector<std::string> lines = splitLines(damaged);
          const std::size_t line = below(lines.size());
          if (copy % 6 == 2)
          {
            lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(line));
          }
          else
          {
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(line), lines[line]);
          }
          damaged = joinLines(lines);
          break;
        }
        case 4: // a header count changed
        {
          std::string header = damaged.substr(0, headerEnd);
          std::vector<std::size_t> digits;
          for (std::size_t i = 0; i < header.size(); ++i)
          {
            if (std::isdigit(static_cast<unsigned char>(header[i])) &&
              (i == 0 || !std::isdigit(static_cast<unsigned char>(header[i - 1]))))
            {
              digits.push_back(i);
            }
          }
          const std::size_t at = digits[below(digits.size())];
          std::size_t length = 0;
          while (at + length < header.size() && std::isdigit(static_cast<unsigned char>(header[at + length])))
          {
            ++length;
          }
          header.replace(at, length, numbers[below(std::size(numbers))]);
          damaged = header + damaged.substr(headerEnd);
          break;
        }
        default: // a header type changed
        {
          std::string header = damaged.substr(0, headerEnd);
          const std::size_t at = header.find(" ", header.find("property", below(headerEnd)) + 1);
          if (at != std::string::npos)
          {
            const std::size_t end = header.find_first_of(" \n", at + 1);
            header.replace(at + 1, end - at - 1, types[below(std::size(types))]);
          }
          damaged = header + damaged.substr(headerEnd);
          break;
        }
      }
      const std::string path = Temp + "/damaged-" + std::to_string(runs) + ".ply";
      std::ofstream(path, std::ios::binary) << damaged;
      const int status = RunTxkMap("--in \"" + path + "\" --out \"" + Temp + "/damaged.vtp\"",
        "damaged-ply.log");
      if (status != 0 && status != 1)
      {
        ++crashes;
        ADD_FAILURE() << name << " copy " << copy << " (" << path << "): status " << status << '\n'
                      << ReadLog("damaged-ply.log");
      }
      else
      {
        std::remove(path.c_str());
      }
    }
  }
  EXPECT_EQ(crashes, 0) << "of " << runs;
}

// PLY and OBJ store texture coordinates as float: double ones beyond its range are refused with
// one error (they were written as Infinity); .vtk keeps them in double.
TEST(TxkMapFailures, RefusesDoubleCoordinatesThatOverflowFloatFiles)
{
  const std::string in = "--in \"" + Models + "/PLY/Wuson.ply\" --double --plane 0,0,0,1e-300,0,0,0,1e-300,0";
  for (const std::string extension : { ".obj", ".ply" })
  {
    ExpectFailure(in + " --out \"" + Temp + "/overflow" + extension + "\"", 1, "beyond the float range");
  }
  ASSERT_EQ(RunTxkMap(in + " --out \"" + Temp + "/overflow.vtk\"", "overflow-vtk.log"), 0)
    << ReadLog("overflow-vtk.log");
}

TEST(TxkMap, HelpDocumentsTheOptions)
{
  ASSERT_EQ(RunTxkMap("--help", "help.log"), 0);
  const std::string help = ReadLog("help.log");
  for (const char* word : { "--plane auto", "--plane bbox", "--cylinder", "--sphere", "--seams",
         "--poles", "--s-range", "--t-range", ".stl", ".ply" })
  {
    EXPECT_NE(help.find(word), std::string::npos) << word;
  }
}

} // namespace

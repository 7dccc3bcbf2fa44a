// readMeshFile on .vtp and legacy .vtk files: what VTK's readers leave to us
// (the files under tests/data/bad are fuzz_vtk_readers' findings, made small).
#include "MeshFileIO.h"
#include "mesh/Errors.h"

#include <gtest/gtest.h>
#include <vtkObject.h>

#include <string>

using namespace plush;

namespace {

std::string dataPath(const std::string& name) { return std::string(PLUSH_TEST_DATA_DIR) + "/" + name; }

// The message readMeshFile refuses `name` with ("" when it reads it), with
// VTK's warnings off as plushlab runs.
std::string refusal(const std::string& name) {
  vtkObject::GlobalWarningDisplayOff();
  struct On {
    ~On() { vtkObject::GlobalWarningDisplayOn(); }
  } on;
  try {
    readMeshFile(dataPath(name));
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MeshFileIO, TetrahedraReadFromVtpAndVtk) {
  for (const char* name : {"tetra.vtp", "tetra.vtk"}) {
    const TriMesh mesh = readMeshFile(dataPath(name));
    EXPECT_EQ(mesh.numVertices(), 4) << name;
    EXPECT_EQ(mesh.numTriangles(), 4) << name;
    EXPECT_EQ(mesh.sourceFace.size(), mesh.triangles.size()) << name;
  }
}

TEST(MeshFileIO, AQuadIsFannedAndKeepsItsFaceAndLabel) {
  const TriMesh mesh = readMeshFile(dataPath("quad_labels.vtk"));
  ASSERT_EQ(mesh.numTriangles(), 3);
  EXPECT_EQ(mesh.sourceFace, (std::vector<int>{0, 0, 1}));
  EXPECT_EQ(mesh.faceLabel, (std::vector<int>{3, 3, 4}));
}

// A polygon naming a point the file does not have: vtkTriangleFilter read
// past the points (SIGSEGV in plushlab info).
TEST(MeshFileIO, APointIdOutOfRangeIsRefusedBeforeTriangulating) {
  EXPECT_NE(refusal("bad/vtk_point_out_of_range.vtk").find("a polygon uses point 900000000 of 4"), std::string::npos)
      << refusal("bad/vtk_point_out_of_range.vtk");
}

// The legacy reader went on after a bad number and faulted on its closed
// stream (SIGSEGV); it is stopped at its first error now.
TEST(MeshFileIO, ABadNumberInALegacyFileIsRefusedWithTheReadersMessage) {
  const std::string why = refusal("bad/vtk_bad_token.vtk");
  EXPECT_NE(why.find("vtk_bad_token.vtk: not a readable VTK poly data file ("), std::string::npos) << why;
}

// POINTS 1000000000 in a file of 100 bytes: 16 GB allocated before reading.
TEST(MeshFileIO, ALegacyCountTheFileCannotHoldIsRefusedBeforeReading) {
  const std::string why = refusal("bad/vtk_huge_points.vtk");
  EXPECT_NE(why.find("line 5: POINTS declares 1000000000, more than the file's"), std::string::npos) << why;
}

TEST(MeshFileIO, AnXmlCountTheFileCannotHoldIsRefusedBeforeReading) {
  const std::string why = refusal("bad/vtp_huge_points.vtp");
  EXPECT_NE(why.find("NumberOfPoints=\"1000000000\" is more than the file's"), std::string::npos) << why;
}

// CELL_DATA 1 for 4 polygons: read as a mesh whose SourceFace was read past
// its one value (VTK's error reached no observer with warnings off).
TEST(MeshFileIO, ACellArrayShorterThanTheCellsIsRefused) {
  const std::string why = refusal("bad/vtk_short_cell_array.vtk");
  EXPECT_NE(why.find("vtk_short_cell_array.vtk: not a readable VTK poly data file ("), std::string::npos) << why;
}

// A strip of no points: vtkTriangleStrip::DecomposeStrip read address 0.
TEST(MeshFileIO, AStripOfFewerThanThreePointsIsRefused) {
  const std::string why = refusal("bad/vtp_empty_strip.vtp");
  EXPECT_NE(why.find("strip 0 has 0 points, fewer than 3"), std::string::npos) << why;
}

// With VTK's warnings off (as plushlab runs) the readers' errors reached no
// observer, and a garbage .vtp read as an empty mesh.
TEST(MeshFileIO, AGarbageVtpIsUnreadableNotEmpty) {
  const std::string why = refusal("bad/random.vtp");
  EXPECT_NE(why.find("not a readable VTK poly data file"), std::string::npos) << why;
}

// Before version 5 a cell is its size then its ids; a size past the list
// made vtkCellArray::AppendLegacyFormat read beyond it (SIGSEGV).
TEST(MeshFileIO, ALegacyCellPastItsListIsRefusedBeforeReading) {
  const std::string why = refusal("bad/vtk_cell_past_its_list.vtk");
  EXPECT_NE(why.find("line 7: POLYGONS: a cell of 100000000 points, past the 2 values of the list"), std::string::npos)
      << why;
}

// Issue 39, item 9: a missing file says why, and an unknown extension lists
// every format plushlab reads, VTK's too.
TEST(MeshFileIO, AMissingFileSaysWhyAndAnUnknownExtensionListsEveryFormat) {
  for (const char* name : {"does_not_exist.off", "does_not_exist.vtp"}) {
    const std::string why = refusal(name);
    EXPECT_NE(why.find("cannot open file (No such file or directory)"), std::string::npos) << why;
  }
  const std::string why = refusal("cube.xyz");
  EXPECT_NE(why.find("unsupported file extension \".xyz\" (supported: .off, .obj, .ply, .stl, .vtp, .vtk)"),
            std::string::npos)
      << why;
}

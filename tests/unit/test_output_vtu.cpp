// VTU frames and the ParaView series, read back with VTK's own reader and parser.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "framework/output/pvd_series.hpp"
#include "framework/output/vtu_writer.hpp"
#include "test_output_scene.hpp"

namespace tlsph {
namespace {

vtkSmartPointer<vtkUnstructuredGrid> readVtu(const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u);
  return reader->GetOutput();
}

TEST(OutputVtu, PointsFieldsUnitsAndTimeReadBackWithVtk) {
  testing::ScratchDir dir;
  auto body = testing::makeBody("billet", 6);
  const std::string path = dir.file("billet_000000.vtu");
  const Real time = 1.0 / 3.0 * 1e-3;
  writeVtu(path, body->fields, time);
  EXPECT_TRUE(dir.temporaries().empty());

  auto grid = readVtu(path);
  ASSERT_EQ(grid->GetNumberOfPoints(), 6);
  ASSERT_EQ(grid->GetNumberOfCells(), 6);
  EXPECT_EQ(grid->GetCellType(3), VTK_VERTEX);
  for (vtkIdType i = 0; i < 6; ++i) {
    double p[3];
    grid->GetPoint(i, p);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], body->x()[i](c));  // current, not reference
  }

  // Exactly the output fields, in declaration order (position etc. are not output fields).
  vtkPointData* pd = grid->GetPointData();
  ASSERT_EQ(pd->GetNumberOfArrays(), 4);
  EXPECT_STREQ(pd->GetArrayName(0), "temperature");
  EXPECT_STREQ(pd->GetArrayName(1), "velocity");
  EXPECT_STREQ(pd->GetArrayName(2), "deformation_gradient");
  EXPECT_STREQ(pd->GetArrayName(3), "material_id");
  EXPECT_EQ(pd->GetArray("scratch"), nullptr);

  auto* T = pd->GetArray("temperature");
  auto* v = pd->GetArray("velocity");
  auto* F = pd->GetArray("deformation_gradient");
  auto* id = vtkIntArray::SafeDownCast(pd->GetAbstractArray("material_id"));
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(T->GetNumberOfComponents(), 1);
  EXPECT_EQ(v->GetNumberOfComponents(), 3);
  EXPECT_EQ(F->GetNumberOfComponents(), 9);
  EXPECT_EQ(id->GetNumberOfComponents(), 1);
  const auto& Tf = body->fields.require<Real>("temperature", "test");
  const auto& vf = body->fields.require<Vec3>("velocity", "test");
  const auto& Ff = body->fields.require<Mat3>("deformation_gradient", "test");
  const auto& idf = body->fields.require<Index>("material_id", "test");
  for (vtkIdType i = 0; i < 6; ++i) {
    EXPECT_EQ(T->GetComponent(i, 0), Tf[i]);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(v->GetComponent(i, c), vf[i](c));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(F->GetComponent(i, 3 * r + c), Ff[i](r, c)) << "row-major";
    EXPECT_EQ(id->GetValue(i), idf[i]);
  }

  vtkFieldData* fd = grid->GetFieldData();
  auto* t = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("TIME"));
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->GetValue(0), time);
  auto* units = vtkStringArray::SafeDownCast(fd->GetAbstractArray("units"));
  ASSERT_NE(units, nullptr);
  ASSERT_EQ(units->GetNumberOfValues(), 4);
  EXPECT_EQ(units->GetValue(0), "temperature: K");
  EXPECT_EQ(units->GetValue(1), "velocity: m/s");
  EXPECT_EQ(units->GetValue(3), "material_id: 1");
}

TEST(OutputVtu, EmptyBodyWritesAValidFile) {
  testing::ScratchDir dir;
  auto body = testing::makeBody("empty", 0);
  writeVtu(dir.file("empty.vtu"), body->fields, 0.0);
  EXPECT_EQ(readVtu(dir.file("empty.vtu"))->GetNumberOfPoints(), 0);
}

TEST(OutputVtu, SeriesParsesAsAVtkCollection) {
  testing::ScratchDir dir;
  PvdSeries series;
  series.add({0.0, 0, "billet", "billet_000000.vtu"});
  series.add({0.0, 1, "die & co", "die & co_000000.vtu"});
  series.add({1.0 / 3.0, 0, "billet", "billet_000001.vtu"});
  series.write(dir.file("series.pvd"));
  EXPECT_TRUE(dir.temporaries().empty());

  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(dir.file("series.pvd").c_str());
  ASSERT_EQ(parser->Parse(), 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);
  ASSERT_EQ(collection->GetNumberOfNestedElements(), 3);
  vtkXMLDataElement* d = collection->GetNestedElement(1);
  EXPECT_STREQ(d->GetName(), "DataSet");
  EXPECT_STREQ(d->GetAttribute("name"), "die & co");  // escaped in the file, parsed back
  EXPECT_STREQ(d->GetAttribute("part"), "1");
  EXPECT_STREQ(d->GetAttribute("file"), "die & co_000000.vtu");
  double t = -1;
  ASSERT_EQ(collection->GetNestedElement(2)->GetScalarAttribute("timestep", t), 1);
  EXPECT_EQ(t, 1.0 / 3.0);
}

}  // namespace
}  // namespace tlsph

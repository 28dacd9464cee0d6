// Geometry: lattice fills conserve the shape's volume and place particles inside it; particle
// files (CSV, VTU) read back what was written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "framework/geometry.hpp"
#include "scratch_path.hpp"

using namespace tlsph;

namespace {
std::unique_ptr<Geometry> shape(const std::string& yaml) {
  return GeometryRegistry::instance().create(Input::loadString(yaml));
}
double total(const std::vector<Real>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}
}  // namespace

// Reference: the exact volume of the shape (mass = rho0 * volume must be exact).
TEST(Geometry, BoxFillIsExactAndInside) {
  auto box = shape("type: box\nmin: [0, 0, 0]\nmax: [3e-3, 2e-3, 1e-3]\n");
  const auto c = box->fill(0.5e-3);
  EXPECT_EQ(c.X.size(), 6u * 4u * 2u);
  EXPECT_NEAR(total(c.V), 6e-9, 1e-21);
  for (const auto& p : c.X) EXPECT_TRUE(box->contains(p));
  EXPECT_FALSE(box->contains(Vec3(4e-3, 0, 0)));
}

TEST(Geometry, CylinderFillHasExactVolumeAndFlatEnds) {
  // The Taylor rod: diameter 7.6 mm, length 25.4 mm.
  auto cyl = shape("type: cylinder\nradius: 3.8e-3\nlength: 25.4e-3\n");
  const auto c = cyl->fill(0.5e-3);
  EXPECT_NEAR(total(c.V), std::numbers::pi * 3.8e-3 * 3.8e-3 * 25.4e-3, 1e-15);
  double zmin = 1, zmax = -1;
  for (const auto& p : c.X) {
    EXPECT_TRUE(cyl->contains(p));
    zmin = std::min(zmin, p.z());
    zmax = std::max(zmax, p.z());
  }
  const double dz = 25.4e-3 / std::lround(25.4e-3 / 0.5e-3);
  EXPECT_NEAR(zmin, 0.5 * dz, 1e-12);  // first layer half a layer above the base face
  EXPECT_NEAR(zmax, 25.4e-3 - 0.5 * dz, 1e-12);
}

// The auditor's sphere (r 2.5 mm at 1.1 mm: 56 particles) had 14 % too much mass with dr^3 each.
TEST(Geometry, SphereFillHasExactVolumeAndEqualParticles) {
  auto sphere = shape("type: sphere\ncenter: [0, 0, 0]\nradius: 2.5e-3\n");
  const auto c = sphere->fill(1.1e-3);
  ASSERT_EQ(c.X.size(), 56u);
  EXPECT_NEAR(total(c.V), 4.0 / 3.0 * std::numbers::pi * std::pow(2.5e-3, 3), 1e-20);
  for (std::size_t i = 0; i < c.V.size(); ++i) {
    EXPECT_EQ(c.V[i], c.V[0]);  // one volume bit for bit: the pair loops' uniform-volume path
    EXPECT_TRUE(sphere->contains(c.X[i]));
  }
}

TEST(Geometry, CylinderWithTiltedAxis) {
  auto cyl = shape("type: cylinder\nbase: [1, 2, 3]\naxis: [0, 1, 1]\nradius: 1e-3\nlength: 4e-3\n");
  for (const auto& p : cyl->fill(0.25e-3).X) EXPECT_TRUE(cyl->contains(p));
  EXPECT_FALSE(cyl->contains(Vec3(1, 2, 3) - 1e-4 * Vec3(0, 1, 1)));
}

TEST(Geometry, CsvParticleFileReadsBack) {
  const auto path = tlsph::testing::scratchPath("particles.csv");
  std::ofstream(path) << "# a comment\nx,y,z,volume\n0,0,0,1e-9\n0.001, 0.002 ,0.003,2e-9\n";
  const auto c = readParticleFile(path.string(), 5e-9);
  ASSERT_EQ(c.X.size(), 2u);
  EXPECT_EQ(c.X[1], Vec3(0.001, 0.002, 0.003));
  EXPECT_EQ(c.V[1], 2e-9);
}

// As spreadsheets write "CSV UTF-8": the byte-order mark made the header 'found' and
// 'expected' look the same in the error.
TEST(Geometry, CsvWithAByteOrderMarkReadsBack) {
  const auto path = tlsph::testing::scratchPath("bom.csv");
  std::ofstream(path) << "\xEF\xBB\xBFx,y,z\n0,0,0\n0.001,0,0\n";
  const auto c = readParticleFile(path.string(), 1e-9);
  ASSERT_EQ(c.X.size(), 2u);
  EXPECT_EQ(c.X[1], Vec3(0.001, 0, 0));
}

TEST(Geometry, CsvWithoutVolumeUsesDefault) {
  const auto path = tlsph::testing::scratchPath("particles_nov.csv");
  std::ofstream(path) << "x,y,z\n0,0,0\n";
  EXPECT_EQ(readParticleFile(path.string(), 5e-9).V[0], 5e-9);
}

TEST(Geometry, BadCsvNamesLineAndColumn) {
  const auto path = tlsph::testing::scratchPath("particles_bad.csv");
  std::ofstream(path) << "x,y,z\n0,0,0\n1,2\n";
  try {
    readParticleFile(path.string(), 1.0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particles_bad.csv:3: found 2 values, expected 3"),
              std::string::npos) << e.what();
  }
}

TEST(Geometry, VtuParticleFileReadsBack) {
  const auto path = tlsph::testing::scratchPath("particles.vtu");
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->InsertNextPoint(0, 0, 0);
  pts->InsertNextPoint(1e-3, 0, 0);
  vtkNew<vtkDoubleArray> vol;
  vol->SetName("volume");
  vol->InsertNextValue(1e-9);
  vol->InsertNextValue(3e-9);
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(pts);
  grid->GetPointData()->AddArray(vol);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(grid);
  ASSERT_EQ(w->Write(), 1);
  const auto c = readParticleFile(path.string(), 1.0);
  ASSERT_EQ(c.X.size(), 2u);
  EXPECT_EQ(c.X[1], Vec3(1e-3, 0, 0));
  EXPECT_EQ(c.V[1], 3e-9);
}

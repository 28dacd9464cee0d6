// checkpoint.h5: layout checked with HDF5's own C API (bit-exact), restore, and its errors.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <fstream>

#include "framework/errors.hpp"
#include "framework/output/checkpoint.hpp"
#include "test_output_scene.hpp"

namespace tlsph {
namespace {

// Minimal raw readers: the test must not trust the code it checks.
struct H5File {
  hid_t id;
  explicit H5File(const std::string& p) : id(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~H5File() {
    if (id >= 0) H5Fclose(id);
  }
};

std::vector<hsize_t> dims(hid_t file, const std::string& path) {
  hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << path;
  hid_t s = H5Dget_space(d);
  std::vector<hsize_t> out(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
  H5Sget_simple_extent_dims(s, out.data(), nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return out;
}

template <class T>
std::vector<T> read(hid_t file, const std::string& path, hid_t memType, std::size_t n) {
  std::vector<T> out(n);
  hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(H5Dread(d, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), 0) << path;
  H5Dclose(d);
  return out;
}

std::string stringAttribute(hid_t file, const std::string& object, const std::string& name) {
  hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  std::string s(H5Tget_size(t), '\0');
  H5Aread(a, t, s.data());
  H5Tclose(t);
  H5Aclose(a);
  return std::string(s.c_str());
}

template <class T>
T rootAttribute(hid_t file, const std::string& name, hid_t memType) {
  T v{};
  hid_t a = H5Aopen(file, name.c_str(), H5P_DEFAULT);
  H5Aread(a, memType, &v);
  H5Aclose(a);
  return v;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(OutputCheckpoint, LayoutAndValuesAreBitExactInHdf5) {
  testing::ScratchDir dir;
  Scene scene = testing::makeScene(5);
  ModuleState state{{"thermal", {{"previous_rate", {1.0 / 3.0, -2.5, 1e-310}}}}};
  const std::string path = dir.file("checkpoint.h5");
  writeCheckpoint(path, scene, state);
  EXPECT_TRUE(dir.temporaries().empty());

  H5File f(path);
  ASSERT_GE(f.id, 0);
  EXPECT_TRUE(sameBits(rootAttribute<double>(f.id, "time", H5T_NATIVE_DOUBLE), scene.time));
  EXPECT_EQ(rootAttribute<std::int64_t>(f.id, "step", H5T_NATIVE_INT64), 42);
  EXPECT_EQ(rootAttribute<std::int32_t>(f.id, "format_version", H5T_NATIVE_INT32),
            kCheckpointFormatVersion);

  const Body& b = *scene.bodies[0];
  const std::string g = "/bodies/billet/";
  // Every field is saved, output or not.
  for (const auto& name : b.fields.names())
    EXPECT_GT(H5Lexists(f.id, (g + name).c_str(), H5P_DEFAULT), 0) << name;

  EXPECT_EQ(dims(f.id, g + "temperature"), (std::vector<hsize_t>{5}));
  EXPECT_EQ(dims(f.id, g + "position"), (std::vector<hsize_t>{5, 3}));
  EXPECT_EQ(dims(f.id, g + "deformation_gradient"), (std::vector<hsize_t>{5, 3, 3}));
  EXPECT_EQ(dims(f.id, g + "material_id"), (std::vector<hsize_t>{5}));

  auto T = read<double>(f.id, g + "temperature", H5T_NATIVE_DOUBLE, 5);
  auto x = read<double>(f.id, g + "position", H5T_NATIVE_DOUBLE, 15);
  auto F = read<double>(f.id, g + "deformation_gradient", H5T_NATIVE_DOUBLE, 45);
  auto id = read<std::int32_t>(f.id, g + "material_id", H5T_NATIVE_INT32, 5);
  const auto& Tf = b.fields.require<Real>("temperature", "test");
  const auto& Ff = b.fields.require<Mat3>("deformation_gradient", "test");
  const auto& idf = b.fields.require<Index>("material_id", "test");
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_TRUE(sameBits(T[i], Tf[i]));
    for (int c = 0; c < 3; ++c) EXPECT_TRUE(sameBits(x[3 * i + c], b.x()[i](c)));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_TRUE(sameBits(F[9 * i + 3 * r + c], Ff[i](r, c)));
    EXPECT_EQ(id[i], idf[i]);
  }
  hid_t d = H5Dopen2(f.id, (g + "material_id").c_str(), H5P_DEFAULT);
  hid_t t = H5Dget_type(d);
  EXPECT_EQ(H5Tget_class(t), H5T_INTEGER);
  EXPECT_EQ(H5Tget_size(t), 4u);
  H5Tclose(t);
  H5Dclose(d);
  EXPECT_EQ(stringAttribute(f.id, g + "temperature", "unit"), "K");
  EXPECT_EQ(stringAttribute(f.id, g + "velocity", "unit"), "m/s");
  EXPECT_EQ(dims(f.id, "/bodies/die/temperature"), (std::vector<hsize_t>{7}));

  const Tool& tool = *scene.tools[0];
  auto disp = read<double>(f.id, "/tools/punch/displacement", H5T_NATIVE_DOUBLE, 3);
  auto force = read<double>(f.id, "/tools/punch/force", H5T_NATIVE_DOUBLE, 3);
  auto work = read<double>(f.id, "/tools/punch/work", H5T_NATIVE_DOUBLE, 1);
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(sameBits(disp[c], tool.displacement()(c)));
    EXPECT_TRUE(sameBits(force[c], tool.force(c)));
  }
  EXPECT_TRUE(sameBits(work[0], 0.3));
  EXPECT_EQ(stringAttribute(f.id, "/tools/punch/force", "unit"), "N");

  auto rate = read<double>(f.id, "/modules/thermal/previous_rate", H5T_NATIVE_DOUBLE, 3);
  EXPECT_TRUE(sameBits(rate[2], 1e-310));
}

TEST(OutputCheckpoint, ReadRestoresFieldsToolsTimeAndModuleState) {
  testing::ScratchDir dir;
  Scene saved = testing::makeScene(5);
  ModuleState state{{"thermal", {{"previous_rate", {1.0, 2.0}}, {"empty", {}}}}};
  writeCheckpoint(dir.file("checkpoint.h5"), saved, state);

  // A freshly built scene (as a restart would build it from the case), in a different state.
  Scene fresh;
  for (const auto& b : saved.bodies) {
    fresh.bodies.push_back(testing::makeBody(b->name(), b->size()));
    fresh.bodies.back()->fields.require<Real>("temperature", "test")[0] = -1.0;
    fresh.bodies.back()->x()[1] = Vec3::Zero();
  }
  fresh.tools.push_back(testing::makeTool("punch"));
  fresh.tools[0]->move(1e-6 / 3.0);  // Tool has no displacement setter yet: same motion

  ModuleState got = readCheckpoint(dir.file("checkpoint.h5"), fresh);
  EXPECT_EQ(got, state);
  EXPECT_EQ(fresh.time, saved.time);
  EXPECT_EQ(fresh.step, 42);
  for (std::size_t k = 0; k < saved.bodies.size(); ++k) {
    const FieldStore& a = saved.bodies[k]->fields;
    FieldStore& b = fresh.bodies[k]->fields;
    for (const auto& name : a.names()) EXPECT_EQ(a.storage(name), b.storage(name)) << name;
  }
  EXPECT_EQ(fresh.tools[0]->force, saved.tools[0]->force);
  EXPECT_EQ(fresh.tools[0]->work, saved.tools[0]->work);
  EXPECT_EQ(fresh.tools[0]->displacement(), saved.tools[0]->displacement());
}

// The message must contain every one of `needles` and the scene must be left unchanged.
void expectInputError(const std::string& path, Scene& scene,
                      const std::vector<std::string>& needles) {
  const Real T0 = scene.bodies.empty() ? 0.0
                                       : scene.bodies[0]->fields.require<Real>("temperature", "t")[0];
  const long step = scene.step;
  try {
    readCheckpoint(path, scene);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    for (const auto& n : needles)
      EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
  EXPECT_EQ(scene.step, step);
  if (!scene.bodies.empty())
    EXPECT_EQ(scene.bodies[0]->fields.require<Real>("temperature", "t")[0], T0);
}

TEST(OutputCheckpoint, ParticleCountMismatchIsAClearError) {
  testing::ScratchDir dir;
  Scene saved = testing::makeScene(5);
  writeCheckpoint(dir.file("checkpoint.h5"), saved);
  Scene other;
  other.bodies.push_back(testing::makeBody("billet", 6));
  other.step = 3;
  expectInputError(dir.file("checkpoint.h5"), other,
                   {"checkpoint.h5", "body 'billet'", "5", "6", "particle count"});
}

TEST(OutputCheckpoint, MissingBodyFieldOrToolIsAClearError) {
  testing::ScratchDir dir;
  Scene saved = testing::makeScene(5);
  writeCheckpoint(dir.file("checkpoint.h5"), saved);

  Scene unknownBody;
  unknownBody.bodies.push_back(testing::makeBody("anvil", 5));
  expectInputError(dir.file("checkpoint.h5"), unknownBody, {"body 'anvil'", "billet", "die"});

  Scene extraField;
  extraField.bodies.push_back(testing::makeBody("billet", 5));
  extraField.bodies[0]->fields.declare<Real>("damage", "fracture", "1", 0.0);
  expectInputError(dir.file("checkpoint.h5"), extraField, {"field 'damage'", "body 'billet'"});

  Scene withTool;
  withTool.bodies.push_back(testing::makeBody("billet", 5));
  withTool.tools.push_back(testing::makeTool("anvil"));
  expectInputError(dir.file("checkpoint.h5"), withTool, {"tool 'anvil'", "punch"});
}

TEST(OutputCheckpoint, FieldTypeMismatchIsAClearError) {
  testing::ScratchDir dir;
  Scene saved;
  saved.bodies.push_back(testing::makeBody("billet", 4));
  saved.bodies[0]->fields.declare<Index>("phase", "metallurgy", "1", 0);
  writeCheckpoint(dir.file("checkpoint.h5"), saved);
  Scene other;
  other.bodies.push_back(testing::makeBody("billet", 4));
  other.bodies[0]->fields.declare<Vec3>("phase", "metallurgy", "1", Vec3::Zero());
  expectInputError(dir.file("checkpoint.h5"), other, {"field 'phase'", "integers"});
}

TEST(OutputCheckpoint, MissingOrForeignFileIsAClearError) {
  testing::ScratchDir dir;
  Scene scene = testing::makeScene(3);
  expectInputError(dir.file("nothing.h5"), scene, {"nothing.h5", "no such file"});
  { std::ofstream(dir.file("text.h5")) << "not hdf5\n"; }
  expectInputError(dir.file("text.h5"), scene, {"text.h5", "not an HDF5 file"});
}

TEST(OutputCheckpoint, RewriteReplacesTheFileWhole) {
  testing::ScratchDir dir;
  Scene scene = testing::makeScene(3);
  writeCheckpoint(dir.file("checkpoint.h5"), scene);
  scene.step = 43;
  writeCheckpoint(dir.file("checkpoint.h5"), scene);
  H5File f(dir.file("checkpoint.h5"));
  EXPECT_EQ(rootAttribute<std::int64_t>(f.id, "step", H5T_NATIVE_INT64), 43);
  EXPECT_TRUE(dir.temporaries().empty());
}

}  // namespace
}  // namespace tlsph

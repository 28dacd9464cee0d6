// OutputManager: the `output:` section, what is written when, and the files of a whole run.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkUnstructuredGrid.h>

#include "framework/errors.hpp"
#include "framework/module.hpp"
#include "framework/output/output_manager.hpp"
#include "test_output_scene.hpp"

namespace tlsph {
namespace {

class FakeModule : public Module {
 public:
  std::string name() const override { return "fake"; }
  void advance(Scene&, Real, Real) override {}
  void recordHistory(const Scene& scene, HistoryRow& row) const override {
    row.set("kinetic_energy", "J", 0.5 * static_cast<Real>(scene.step));
  }
};

std::vector<std::unique_ptr<Module>> fakeModules() {
  std::vector<std::unique_ptr<Module>> m;
  m.push_back(std::make_unique<FakeModule>());
  return m;
}

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

Input outputSection(const std::string& yaml) { return Input::loadString(yaml, "case.yaml"); }

int countFrames(const testing::ScratchDir& dir) {
  int n = 0;
  if (!std::filesystem::exists(dir.path() / "out/frames")) return 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "out/frames"))
    n += e.path().extension() == ".vtu";
  return n;
}

// Steps the scene from 0 to `steps` the way the simulation loop does.
void run(OutputManager& out, Scene& scene, long steps, Real dt) {
  auto modules = fakeModules();
  scene.step = 0;
  scene.time = 0.0;
  out.afterStep(scene, modules, true);
  for (long s = 1; s <= steps; ++s) {
    scene.step = s;
    scene.time += dt;
    scene.tools[0]->move(dt);
    out.afterStep(scene, modules);
  }
  out.afterStep(scene, modules, true);
}

TEST(OutputManager, SchemaDefaultsAndValidation) {
  Schema s = OutputManager::schema();
  EXPECT_EQ(s.name(), "output");
  for (const char* key : {"frames", "frames_every_steps", "frames_every_seconds",
                          "history_every_steps", "checkpoint", "checkpoint_every_steps"}) {
    ASSERT_NE(s.find(key), nullptr) << key;
    EXPECT_FALSE(s.find(key)->required) << key;
    EXPECT_FALSE(s.find(key)->doc.empty()) << key;
  }
  EXPECT_EQ(s.find("frames_every_seconds")->unit, "s");
  testing::ScratchDir dir;
  EXPECT_THROW(OutputManager(outputSection("history_every_steps: -1\n"), dir.file("o")), InputError);
  EXPECT_THROW(OutputManager(outputSection("frames_every_secs: 1\n"), dir.file("o")), InputError);
  OutputManager defaults(Input(), dir.file("o"));  // no output: section at all
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("o")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("o/frames")));  // created lazily
}

TEST(OutputManager, StepScheduleWritesEachOutputOncePerStep) {
  testing::ScratchDir dir;
  Scene scene = testing::makeScene(4);
  OutputManager out(outputSection("frames_every_steps: 2\nhistory_every_steps: 1\n"
                                  "checkpoint_every_steps: 3\n"),
                    dir.file("out"));
  run(out, scene, 5, 1e-4);

  // Frames at steps 0, 2, 4 and the final forced one at 5, for both bodies.
  EXPECT_EQ(out.framesWritten(), 4);
  EXPECT_EQ(countFrames(dir), 8);
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/frames/billet_000003.vtu")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/frames/die_000003.vtu")));

  // One history row per step 0..5: the final forced call at step 5 adds none.
  auto h = lines(dir.file("out/history.csv"));
  ASSERT_EQ(h.size(), 7u);
  EXPECT_EQ(h[0],
            "time [s],step [1],kinetic_energy [J],punch_force_x [N],punch_force_y [N],"
            "punch_force_z [N],punch_displacement_x [m],punch_displacement_y [m],"
            "punch_displacement_z [m],punch_work [J]");
  EXPECT_EQ(h[1].substr(0, 6), "0,0,0,");
  EXPECT_EQ(h[6].substr(h[6].find(',') + 1, 5), "5,2.5");

  // series.pvd lists every frame of every body with its part index.
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(dir.file("out/frames/series.pvd").c_str());
  ASSERT_EQ(parser->Parse(), 1);
  vtkXMLDataElement* c = parser->GetRootElement()->FindNestedElementWithName("Collection");
  ASSERT_EQ(c->GetNumberOfNestedElements(), 8);
  EXPECT_STREQ(c->GetNestedElement(7)->GetAttribute("name"), "die");
  EXPECT_STREQ(c->GetNestedElement(7)->GetAttribute("part"), "1");
  EXPECT_STREQ(c->GetNestedElement(7)->GetAttribute("file"), "die_000003.vtu");

  // The last frame holds the final positions.
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(dir.file("out/frames/die_000003.vtu").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 6);

  EXPECT_TRUE(std::filesystem::exists(out.checkpointPath()));
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST(OutputManager, TimeScheduleWritesAFrameEachInterval) {
  testing::ScratchDir dir;
  Scene scene = testing::makeScene(3);
  OutputManager out(outputSection("frames_every_steps: 0\nframes_every_seconds: 1.0e-3\n"),
                    dir.file("out"));
  run(out, scene, 6, 4e-4);  // t = 0, 0.4, 0.8, 1.2*, 1.6, 2.0*, 2.4 ms, then final*
  EXPECT_EQ(out.framesWritten(), 4);
}

TEST(OutputManager, FramesOffWritesNoFramesDirectory) {
  testing::ScratchDir dir;
  Scene scene = testing::makeScene(3);
  OutputManager out(outputSection("frames: false\ncheckpoint: false\n"), dir.file("out"));
  run(out, scene, 3, 1e-4);
  EXPECT_FALSE(std::filesystem::exists(dir.file("out/frames")));
  EXPECT_FALSE(std::filesystem::exists(out.checkpointPath()));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/history.csv")));
}

TEST(OutputManager, CheckpointCarriesModuleStateAndReadsBack) {
  testing::ScratchDir dir;
  Scene scene = testing::makeScene(3);
  OutputManager out(Input(), dir.file("out"));
  out.addModuleState("fake", [] { return ModuleArrays{{"memory", {1.5, 2.5}}}; });
  out.writeCheckpoint(scene);

  Scene fresh = testing::makeScene(3);
  fresh.time = 0.0;
  fresh.step = 0;
  ModuleState state = readCheckpoint(out.checkpointPath(), fresh);
  EXPECT_EQ(state.at("fake").at("memory"), (std::vector<Real>{1.5, 2.5}));
  EXPECT_EQ(fresh.step, 42);
}

TEST(OutputManager, SummaryIsPrettyJson) {
  testing::ScratchDir dir;
  OutputManager out(Input(), dir.file("out"));
  nlohmann::json summary = {{"case", "taylor"}, {"steps", 1200}, {"wall_time_s", 1.0 / 3.0}};
  out.writeSummary(summary);
  std::ifstream in(dir.file("out/summary.json"));
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("\n  \"case\": \"taylor\""), std::string::npos);  // indent 2
  EXPECT_EQ(nlohmann::json::parse(text.str()), summary);
  EXPECT_TRUE(dir.temporaries().empty());
}

}  // namespace
}  // namespace tlsph

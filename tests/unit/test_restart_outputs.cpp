// Restart building blocks: the module state packing (StateWriter/StateReader: bit-exact, named
// errors), history.csv continued after a checkpoint (HistoryWriter::resume drops the rows after
// the checkpoint's step and appends), series.pvd read back (PvdSeries::read, exact times).
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/output/history_writer.hpp"
#include "framework/output/module_state.hpp"
#include "framework/output/pvd_series.hpp"
#include "test_output_scene.hpp"

namespace tlsph {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(RestartState, PacksAndRestoresBitForBit) {
  ModuleArrays a;
  StateWriter w(a, "p.");
  std::vector<Mat3> m(2);
  m[0] << 1.0 / 3.0, 2, 3, 4, 5, 6, 7, 8, 1e-310;
  m[1] = Mat3::Identity() * -0.0;
  std::vector<Vec3> v{Vec3(0.1, 0.2, 0.3)};
  w.put("m", m);
  w.put("v", v);
  w.put("count", 123456789012L);
  w.put("x", 0.1);
  EXPECT_EQ(a.at("p.m").size(), 18u);

  const StateReader r(a, "module 'test'", "p.");
  std::vector<Mat3> m2(2);
  std::vector<Vec3> v2(1);
  r.get("m", m2);
  r.get("v", v2);
  EXPECT_EQ(std::memcmp(m2.data(), m.data(), sizeof(Mat3) * 2), 0);
  EXPECT_EQ(std::memcmp(v2.data(), v.data(), sizeof(Vec3)), 0);
  EXPECT_EQ(r.integer("count"), 123456789012L);
  EXPECT_EQ(r.real("x"), 0.1);
  EXPECT_EQ(withPrefix(a, "p.").count("m"), 1u);

  // Missing and mis-sized arrays name the owner and the array.
  try {
    r.real("absent");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("module 'test'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("p.absent"), std::string::npos);
  }
  std::vector<Vec3> wrong(3);
  EXPECT_THROW(r.get("v", wrong), InputError);
}

TEST(RestartHistory, ResumeDropsRowsAfterTheCheckpointAndAppends) {
  testing::ScratchDir dir;
  const std::string path = dir.file("history.csv");
  // One row of the two columns (a row takes each column once).
  auto row = [](Real energy) {
    HistoryRow r;
    r.set("energy", "J", energy);
    r.set("force", "N", -1.0 / 3.0);
    return r;
  };
  {
    HistoryWriter h(path);
    for (long step : {0, 10, 20, 30}) h.write(1e-3 * step, step, row(0.1 * step));
  }
  const std::string upTo20 = [&] {
    HistoryWriter h(dir.file("ref.csv"));
    for (long step : {0, 10, 20, 30}) {
      h.write(1e-3 * step, step, row(0.1 * step));
      if (step == 20) return slurp(dir.file("ref.csv"));
    }
    return std::string();
  }();
  HistoryWriter h(path);
  h.resume(20);
  EXPECT_EQ(slurp(path), upTo20);  // rows 0, 10, 20 kept, 30 dropped
  EXPECT_EQ(h.rows(), 3u);
  ASSERT_EQ(h.header().size(), 4u);
  EXPECT_EQ(h.header()[3], "force [N]");
  h.write(0.03, 30, row(3.0));  // appends with the same columns
  EXPECT_EQ(slurp(path).substr(0, upTo20.size()), upTo20);
  EXPECT_EQ(h.rows(), 4u);
  HistoryRow other;
  other.set("energy", "J", 1.0);
  EXPECT_THROW(h.write(0.04, 40, other), SetupError);  // the column set is still enforced
}

TEST(RestartPvd, ReadsBackWhatWasWritten) {
  testing::ScratchDir dir;
  PvdSeries s;
  s.add({1.0 / 3.0, 0, "bar & <die>", "bar_000000.vtu"});
  s.add({2.0 / 3.0, 1, "die", "die_000001.vtu"});
  s.write(dir.file("series.pvd"));
  const PvdSeries r = PvdSeries::read(dir.file("series.pvd"));
  ASSERT_EQ(r.dataSets().size(), 2u);
  EXPECT_EQ(r.dataSets()[0].time, 1.0 / 3.0);
  EXPECT_EQ(r.dataSets()[0].name, "bar & <die>");
  EXPECT_EQ(r.dataSets()[1].part, 1);
  EXPECT_EQ(r.xml(), s.xml());
  EXPECT_TRUE(PvdSeries::read(dir.file("none.pvd")).dataSets().empty());
}

}  // namespace
}  // namespace tlsph

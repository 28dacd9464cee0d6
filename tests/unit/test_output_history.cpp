// history.csv: header, exact values, fixed column set.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/output/history_writer.hpp"
#include "test_output_scene.hpp"

namespace tlsph {
namespace {

std::vector<std::string> lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
  return cells;
}

HistoryRow row(Real energy, Real force) {
  HistoryRow r;
  r.set("kinetic_energy", "J", energy);
  r.set("punch_force_z", "N", force);
  return r;
}

TEST(OutputHistory, HeaderAndValuesReadBackExactly) {
  testing::ScratchDir dir;
  HistoryWriter h(dir.file("history.csv"));
  const Real t0 = 0.1 / 3.0, e0 = 2.0 / 3.0, f0 = -1e-300 / 7.0;
  h.write(t0, 0, row(e0, f0));
  h.write(0.2, 10, row(1.0 / 7.0, 12345.678901234567));

  auto l = lines(dir.file("history.csv"));
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0], "time [s],step [1],kinetic_energy [J],punch_force_z [N]");
  auto c = split(l[1]);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(std::strtod(c[0].c_str(), nullptr), t0);  // bit-exact round trip
  EXPECT_EQ(c[1], "0");
  EXPECT_EQ(std::strtod(c[2].c_str(), nullptr), e0);
  EXPECT_EQ(std::strtod(c[3].c_str(), nullptr), f0);
  c = split(l[2]);
  EXPECT_EQ(c[1], "10");
  EXPECT_EQ(std::strtod(c[3].c_str(), nullptr), 12345.678901234567);
  EXPECT_EQ(h.rows(), 2u);
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST(OutputHistory, ColumnsOfLaterRowsMayComeInAnotherOrder) {
  testing::ScratchDir dir;
  HistoryWriter h(dir.file("history.csv"));
  h.write(0.0, 0, row(1.0, 2.0));
  HistoryRow swapped;
  swapped.set("punch_force_z", "N", 4.0);
  swapped.set("kinetic_energy", "J", 3.0);
  h.write(1.0, 1, swapped);
  EXPECT_EQ(lines(dir.file("history.csv"))[2], "1,1,3,4");
}

void expectSetupError(HistoryWriter& h, const HistoryRow& r, const std::string& needle) {
  try {
    h.write(1.0, 7, r);
    FAIL() << "expected a SetupError mentioning " << needle;
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(OutputHistory, MissingOrExtraColumnIsASetupErrorNamingIt) {
  testing::ScratchDir dir;
  HistoryWriter h(dir.file("history.csv"));
  h.write(0.0, 0, row(1.0, 2.0));

  HistoryRow missing;
  missing.set("kinetic_energy", "J", 1.0);
  expectSetupError(h, missing, "punch_force_z");

  HistoryRow extra = row(1.0, 2.0);
  extra.set("internal_energy", "J", 5.0);
  expectSetupError(h, extra, "internal_energy");

  HistoryRow unit;
  unit.set("kinetic_energy", "kJ", 1.0);
  unit.set("punch_force_z", "N", 2.0);
  expectSetupError(h, unit, "kinetic_energy");

  // Nothing was written by the refused rows.
  EXPECT_EQ(lines(dir.file("history.csv")).size(), 2u);
}

TEST(OutputHistory, ReservedAndMalformedNamesAreRefused) {
  testing::ScratchDir dir;
  HistoryWriter h(dir.file("history.csv"));
  HistoryRow reserved;
  reserved.set("time", "s", 1.0);
  expectSetupError(h, reserved, "time");
  HistoryRow comma;
  comma.set("a,b", "1", 1.0);
  expectSetupError(h, comma, "a,b");
  EXPECT_FALSE(std::filesystem::exists(dir.file("history.csv")));
}

TEST(OutputHistory, FirstRowReplacesAnOldFile) {
  testing::ScratchDir dir;
  { std::ofstream(dir.file("history.csv")) << "old,run\n1,2\n3,4\n"; }
  HistoryWriter h(dir.file("history.csv"));
  h.write(0.0, 0, row(1.0, 2.0));
  EXPECT_EQ(lines(dir.file("history.csv")).size(), 2u);
}

}  // namespace
}  // namespace tlsph

// The contact between bodies against a symmetry: two identical rods meeting head-on at 221 m/s
// each (cases/taylor_impact/symmetric_rods.yaml) are, by mirror symmetry, each the rod of
// taylor_impact.yaml against its frictionless rigid wall. The cylinder fill of the second rod
// (axis -z) is the mirror image of the first's, so every particle of the interface faces its
// image: the pair's penetration is twice a particle's at the wall, its stiffness half the
// wall's (body_contact.hpp), and the discrete problems are the same. Reference: the wall case,
// whose tool contact and answer are verified on their own (test_tool_contact, the Taylor case
// against the experiment). Tolerance: round-off over the run (measured: 1e-14 relative at
// 1.0 mm, 5e-13 at the default 0.51 mm), asserted at 1e-9 relative on the final dimensions and
// at 1e-6 of the peak on the contact force's history.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "history_column.hpp"

namespace fs = std::filesystem;
using tlsph::testing::historyColumn;

namespace {

// Runs a shipped Taylor case at 1.0 mm (1100 particles a rod), outputs on but frames off.
fs::path runCase(const std::string& file, const std::string& tag, int bodies) {
  const fs::path out = fs::temp_directory_path() / ("tlsph_body_contact_" + tag);
  std::string cmd = std::string(TLSPH_BINARY) + " run " + TLSPH_SOURCE_DIR +
                    "/cases/taylor_impact/" + file + " -o " + out.string() +
                    " --overwrite -q --set output.frames=false";
  for (int b = 0; b < bodies; ++b) cmd += " --set bodies[" + std::to_string(b) + "].spacing=1.0e-3";
  cmd += " > " + out.string() + ".log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << "see " << out.string() << ".log";
  return out;
}

nlohmann::json summary(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(BodyContactTaylor, SymmetricRodsAreTheRodAgainstTheWall) {
  const fs::path wall = runCase("taylor_impact.yaml", "wall", 1);
  const fs::path rods = runCase("symmetric_rods.yaml", "rods", 2);
  const nlohmann::json w = summary(wall), r = summary(rods);
  ASSERT_EQ(r["status"], "completed");
  EXPECT_EQ(r["particles"].get<long>(), 2 * w["particles"].get<long>());
  EXPECT_EQ(r["steps"], w["steps"]);
  const auto &tw = w["metrics"]["taylor"], &tr = r["metrics"]["taylor"];
  for (const char* d : {"H_mm", "D_mm", "W_mm"})
    EXPECT_NEAR(tr[d].get<double>(), tw[d].get<double>(), 1e-9 * tw[d].get<double>()) << d;
  std::printf("rod against its mirror: H %.12f D %.12f W %.12f mm; against the wall: H %.12f "
              "D %.12f W %.12f mm; error %.3f %%\n",
              tr["H_mm"].get<double>(), tr["D_mm"].get<double>(), tr["W_mm"].get<double>(),
              tw["H_mm"].get<double>(), tw["D_mm"].get<double>(), tw["W_mm"].get<double>(),
              tr["error_percent"].get<double>());
  // The force on the rod from its mirror is the wall's reaction on the rod, row by row.
  const std::vector<double> onRod = historyColumn(rods, "contact_rod_mirror_force_z [N]");
  const std::vector<double> onWall = historyColumn(wall, "wall_force_z [N]");
  ASSERT_EQ(onRod.size(), onWall.size());
  double peak = 0.0;
  for (double f : onWall) peak = std::max(peak, std::abs(f));
  ASSERT_GT(peak, 1e5);  // N: the impact's, not round-off
  for (std::size_t k = 0; k < onRod.size(); ++k)
    EXPECT_NEAR(onRod[k], -onWall[k], 1e-6 * peak) << "history row " << k;
  // The energy balance closes as the wall case's does.
  EXPECT_LT(r["mechanics"]["energy_balance_error"].get<double>(), 0.01);
}

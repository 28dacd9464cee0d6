// The main job end to end: the shipped Taylor impact case, run by the command line at its
// default resolution (8600 particles), lands within 3 % of the experiment by the paper's error
// formula (eq. 73; reference: Holmquist & Johnson 1991, H 19.8 mm, D 13.7 mm, W 8.8 mm), and
// its energy balance closes to 1 % of the input (kinetic) energy.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

TEST(TaylorImpactCase, DefaultResolutionWithinThreePercentOfExperiment) {
  const fs::path out = fs::temp_directory_path() / "tlsph_taylor_case";
  const std::string cmd = std::string(TLSPH_BINARY) + " run " + TLSPH_SOURCE_DIR +
                          "/cases/taylor_impact/taylor_impact.yaml -o " + out.string() +
                          " --overwrite -q --set output.frames=false > " + out.string() + ".log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out.string() << ".log";
  std::ifstream in(out / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  const auto& t = s["metrics"]["taylor"];
  std::printf("Taylor: H %.2f D %.2f W %.2f mm, error %.2f %%, %ld steps, %.1f s\n",
              t["H_mm"].get<double>(), t["D_mm"].get<double>(), t["W_mm"].get<double>(),
              t["error_percent"].get<double>(), s["steps"].get<long>(),
              s["wall_time_s"].get<double>());
  EXPECT_EQ(s["particles"].get<long>(), 8600);
  EXPECT_LE(t["error_percent"].get<double>(), 3.0);
  // Each dimension on its own within 5 % (a large error in one cannot hide behind the others).
  EXPECT_NEAR(t["H_mm"].get<double>(), 19.8, 0.05 * 19.8);
  EXPECT_NEAR(t["D_mm"].get<double>(), 13.7, 0.05 * 13.7);
  EXPECT_NEAR(t["W_mm"].get<double>(), 8.8, 0.05 * 8.8);
  EXPECT_LT(s["mechanics"]["energy_balance_error"].get<double>(), 0.01);
  EXPECT_EQ(s["status"], "completed");
}

// Bad input to the hot-upsetting metric (physics/mechanics/forging_metric.cpp) stops `tlsph run`
// with exit code 2 and a message naming file:line, the key, what was found and what was
// expected, before anything is written. The case is the shipped isothermal.yaml with one key
// broken.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "scratch_path.hpp"

namespace fs = std::filesystem;

namespace {

std::string shippedCase() {
  std::ifstream in(std::string(TLSPH_SOURCE_DIR) + "/cases/hot_forging/isothermal.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  // The references by absolute path, so that the copy runs from a scratch folder.
  std::string text = ss.str();
  const std::string relative = "../../../shared/";
  for (auto at = text.find(relative); at != std::string::npos; at = text.find(relative))
    text.replace(at, relative.size(), std::string(TLSPH_SHARED_DIR) + "/");
  return text;
}

// Runs the shipped case with the line that starts with `line` replaced by `to`.
void expectRejected(const std::string& name, const std::string& line, const std::string& to,
                    const std::vector<std::string>& parts) {
  std::string text = shippedCase();
  const auto at = text.find(line);
  ASSERT_NE(at, std::string::npos) << line;
  text.replace(at, text.find('\n', at) - at, to);
  const fs::path dir = tlsph::testing::scratchPath("forging_metric_input");
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml"), out = dir / (name + "_out"),
                 err = dir / (name + ".err");
  fs::remove_all(out);
  std::ofstream(file) << text;
  const std::string cmd = std::string(TLSPH_BINARY) + " run " + file.string() + " -o " +
                          out.string() + " -q 2> " + err.string() + " > /dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(WEXITSTATUS(status), 2) << ss.str();
  EXPECT_FALSE(fs::exists(out)) << "an output folder was created for a bad case";
  for (const auto& p : parts) EXPECT_NE(ss.str().find(p), std::string::npos) << p << " in: " << ss.str();
}

// Requirement: a die condition that is not a velocity boundary condition is found at set-up,
// before the first frame is written (it used to be found at the first history row).
TEST(ForgingMetricInput, UnknownDieConditionIsFoundBeforeAnythingIsWritten) {
  expectRejected("unknown_condition", "    top_condition: top_die", "    top_condition: nodie",
                 {"unknown_condition.yaml:", "metrics[0]", "'nodie_reaction_force_x'"});
}

// Requirement: a particle set the body does not have is named with its key and position.
TEST(ForgingMetricInput, UnknownSetIsNamed) {
  expectRejected("unknown_set", "    top_set: top", "    top_set: tpo",
                 {"unknown_set.yaml:", "top_set", "tpo"});
}

// Requirement: an initial height that is not the specimen's (centres 0 to 15 mm along z) is
// refused: every height and true strain of the run would have been measured from it.
TEST(ForgingMetricInput, InitialHeightMustBeTheSpecimensAlongTheAxis) {
  expectRejected("wrong_height", "    initial_height:", "    initial_height: 10.0e-3",
                 {"wrong_height.yaml:", "metrics[0].initial_height",
                  "found 0.01 m, but the particle layers of body 'billet' along axis (0 0 1) "
                  "span 0.015 m", "to within a spacing"});
}

// Requirement: a reference file that does not exist (relative to the case file) is named.
TEST(ForgingMetricInput, MissingReferenceFileIsNamed) {
  expectRejected("missing_reference",
                 "    reference_force:", "    reference_force: no_such_file.csv",
                 {"missing_reference.yaml:", "reference_force", "no_such_file.csv", "no such file"});
}

// Requirement: comparing the temperature needs a centre reference.
TEST(ForgingMetricInput, TemperatureComparisonNeedsACentreReference) {
  expectRejected("no_centre",
                 "    reference_centre:", "    compare_temperature: true",
                 {"no_centre.yaml:", "compare_temperature", "reference_centre"});
}

// Requirement: a reference file without a column the metric reads, or without data rows, is
// refused at set-up: it was found after the whole run, and an empty file crashed the program.
TEST(ForgingMetricInput, ReferenceCurvesAreReadAtSetUp) {
  const fs::path dir = tlsph::testing::scratchPath("forging_metric_input");
  fs::create_directories(dir);
  std::ofstream(dir / "no_column.csv") << "true_strain,sigma_MPa,F_N\n0,1,2\n0.1,2,3\n";
  std::ofstream(dir / "no_rows.csv") << "true_strain,sigma_avg_MPa,F_N,reduction_mm,t_s\n";
  expectRejected("reference_without_column", "    reference_force:",
                 "    reference_force: " + (dir / "no_column.csv").string(),
                 {"reference_without_column.yaml:", "metrics[0].reference_force",
                  "no column 'sigma_avg_MPa' (columns: true_strain, sigma_MPa, F_N)"});
  expectRejected("reference_without_rows", "    reference_force:",
                 "    reference_force: " + (dir / "no_rows.csv").string(),
                 {"reference_without_rows.yaml:", "metrics[0].reference_force",
                  "with 0 rows of (true_strain, sigma_avg_MPa)", "at least two rows"});
}

// Requirement: a restart whose --set drops the metric (and so its history columns) is refused
// before it continues: it ran 5 steps, then failed at the first history row (exit 3), leaving
// summary.json at the checkpoint's state.
TEST(ForgingMetricInput, RestartThatDropsItsHistoryColumnsIsRefused) {
  const fs::path dir = tlsph::testing::scratchPath("forging_metric_input");
  fs::create_directories(dir);
  const fs::path file = dir / "restart_columns.yaml", out = dir / "restart_columns_out",
                 err = dir / "restart_columns.err";
  fs::remove_all(out);
  std::ofstream(file) << shippedCase();
  const std::string coarse = " -q --set bodies[0].spacing=1.5e-3 --set "
                             "bodies[0].geometry.base=[0,0,-0.75e-3] --set "
                             "bodies[0].geometry.length=16.5e-3";
  const std::string run = std::string(TLSPH_BINARY) + " run " + file.string() + coarse;
  const std::string first = run + " -o " + out.string() + " --set time.end=0.025 > /dev/null";
  ASSERT_EQ(std::system(first.c_str()), 0);
  const auto written = fs::last_write_time(out / "summary.json");
  const int status = std::system((run + " --restart " + (out / "checkpoint.h5").string() +
                                  " --set time.end=0.05 --set metrics=[] 2> " + err.string() +
                                  " > /dev/null").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::stringstream ss;
  ss << std::ifstream(err).rdbuf();
  for (const char* part : {"history.csv: found history columns that the restarted case no longer "
                           "writes", "forging_height [m]", "a restart continues the run's outputs"})
    EXPECT_NE(ss.str().find(part), std::string::npos) << part << " in: " << ss.str();
  EXPECT_EQ(fs::last_write_time(out / "summary.json"), written);
}

}  // namespace

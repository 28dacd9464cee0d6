// The fast subset of the stability suite (cases/stability/suite.yaml, entries `fast: true`),
// run by its own command (tools/stability_suite.py --fast) as CI does, and its verdicts checked
// again here from the report it writes: stable cases completed (exit 0) within the bound of
// their independent reference (Fourier series, analytic plastic work, energy conservation, the
// thermal energy balance: see the case files), unstable ones stopped with exit code 4 and a
// diagnosis naming step, particle and quantity, the rejected one refused at set-up (exit 2).
// Requirements of issue 7 shown here: arkode-dirk within 1 % of the Fourier series at 1000x
// the explicit limit; the 10^5-step elastic vibration's energy drift under 0.5 %.
// About 1 minute on one core.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Row = std::map<std::string, std::string>;

// report.csv as written by tools/stability_suite.py (quoted fields may hold commas).
std::vector<Row> readCsv(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> records;
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  char c;
  while (in.get(c)) {
    if (quoted) {
      if (c == '"') {
        if (in.peek() == '"') field += static_cast<char>(in.get());
        else quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field), field.clear();
    } else if (c == '\n') {
      fields.push_back(field), field.clear();
      records.push_back(fields), fields.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  std::vector<Row> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    Row row;
    for (std::size_t k = 0; k < records[0].size() && k < records[r].size(); ++k)
      row[records[0][k]] = records[r][k];
    rows.push_back(row);
  }
  return rows;
}

const Row* find(const std::vector<Row>& rows, const std::string& name) {
  for (const Row& r : rows)
    if (r.at("case") == name) return &r;
  return nullptr;
}

// One test, not three: ctest runs every TEST as its own process, and the subset (about a
// minute) must run once. Requirements:
//  1. every case of the fast subset shows its expected verdict, checked from the report's
//     columns and not only from the suite command's own "held": stable -> exit 0 and the error
//     against the reference within the bound stated in suite.yaml; unstable -> exit 4 and a
//     diagnosis with step, particle and a hint; rejected -> exit 2 or 3 with a message;
//  2. (issue 7) implicit thermal integration stable and within 1 % of the Fourier series (of
//     the range and of the amplitude left) at 1000x the explicit limit;
//  3. (issue 7) the energy drift of the 10^5-step elastic run under 0.5 %.
TEST(StabilitySuite, FastSubsetHoldsEveryVerdict) {
  const fs::path dir = fs::temp_directory_path() / "tlsph_stability_fast";
  fs::remove_all(dir);
  const std::string log = dir.string() + ".log";
  // Debian's interpreter, which has python3-yaml (tools/setup.sh); a pyenv python may not.
  const std::string cmd = std::string("/usr/bin/python3 ") + TLSPH_SOURCE_DIR +
                          "/tools/stability_suite.py --fast --tlsph " + TLSPH_BINARY + " --out " +
                          (dir / "runs").string() + " --report-dir " + (dir / "report").string() +
                          " > " + log + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::vector<Row> rows = readCsv(dir / "report" / "report.csv");
  ASSERT_GE(rows.size(), 15u) << "see " << log;

  for (const Row& r : rows) {
    const std::string& name = r.at("case");
    const std::string& expected = r.at("expected");
    const int code = std::stoi(r.at("exit_code"));
    EXPECT_EQ(r.at("held"), "yes") << name;
    if (expected == "stable") {
      EXPECT_EQ(code, 0) << name;
      ASSERT_NE(r.at("error_vs_reference"), "-") << name;
      EXPECT_LE(std::stod(r.at("error_vs_reference")), std::stod(r.at("error_bound"))) << name;
    } else if (expected == "unstable") {
      EXPECT_EQ(code, 4) << name;
      const std::string& d = r.at("diagnosis");
      EXPECT_NE(d.find("step "), std::string::npos) << name << ": " << d;
      EXPECT_NE(d.find("particle "), std::string::npos) << name << ": " << d;
      EXPECT_NE(d.find("Hint:"), std::string::npos) << name << ": " << d;
    } else {
      EXPECT_TRUE(code == 2 || code == 3) << name;
      EXPECT_FALSE(r.at("diagnosis").empty()) << name;
    }
  }
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "see " << log;

  const Row* implicit = find(rows, "copper_slab_arkode_dirk_1000x");
  ASSERT_NE(implicit, nullptr) << "see " << log;
  EXPECT_EQ(implicit->at("stable"), "yes");
  EXPECT_GE(std::stod(implicit->at("step_ratio")), 1000.0 * (1 - 1e-2));
  EXPECT_LT(std::stod(implicit->at("error_vs_reference")), 0.01);

  const Row* drift = find(rows, "elastic_vibration_1e5_steps");
  ASSERT_NE(drift, nullptr) << "see " << log;
  EXPECT_EQ(drift->at("stable"), "yes");
  EXPECT_EQ(drift->at("steps"), "100000");
  EXPECT_LT(std::stod(drift->at("energy_balance_error")), 0.005);
}

}  // namespace

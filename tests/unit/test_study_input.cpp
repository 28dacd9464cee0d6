// Bad study files: `tlsph study` refuses them with exit code 2 and a message that names the
// study file's line and key before the first run (or, for what only a summary can tell, after
// the first), never hands its text to a shell, and keeps going past an unstable setting.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_path.hpp"

namespace fs = std::filesystem;

namespace {

// The 2 mm steel box of test_case_errors.cpp's mechanicsCase(): 0.1 s a run.
const char* kCase =
    "materials:\n"
    "  - name: steel\n"
    "    density: 7800\n"
    "    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}\n"
    "bodies:\n"
    "  - name: block\n"
    "    material: steel\n"
    "    geometry: {type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}\n"
    "    spacing: 0.5e-3\n"
    "modules:\n"
    "  mechanics: {}\n"
    "time: {end: 1.0e-6}\n";

// Three lines, so that a study's families start at line 4 and its first setting at line 7.
const std::string kHead =
    "case: case.yaml\noutput: out_t\nerror_metric: mechanics.energy_balance_error\n";

std::string setting(const std::string& label, const std::string& set = "") {
  return "      - {label: " + label + ", set: \"" + set + "\"}\n";
}
std::string family(const std::string& name, const std::string& settings) {
  return "  - name: " + name + "\n    settings:\n" + settings;
}
std::string families(const std::string& list) { return "families:\n" + list; }

struct StudyRun {
  int exitCode;
  std::string out, err;
  fs::path dir;  // holds case.yaml and, unless the study names another, out_t/
};

std::string readText(const fs::path& file) {
  std::stringstream ss;
  ss << std::ifstream(file).rdbuf();
  return ss.str();
}

// A fresh folder `name` with case.yaml and `sub`/study.yaml, then `tlsph study` on it.
StudyRun runStudy(const std::string& name, const std::string& study, const std::string& sub = "",
                  const fs::path& studyPath = "") {
  const fs::path dir = tlsph::testing::scratchPath(name);
  fs::remove_all(dir);
  fs::create_directories(dir / sub);
  std::ofstream(dir / "case.yaml") << kCase;
  const fs::path file = studyPath.empty() ? dir / sub / "study.yaml" : studyPath;
  if (studyPath.empty()) std::ofstream(file) << study;
  const std::string cmd = std::string(TLSPH_BINARY) + " study " + file.string() + " > " +
                          (dir / "stdout").string() + " 2> " + (dir / "stderr").string();
  const int status = std::system(cmd.c_str());
  return {WEXITSTATUS(status), readText(dir / "stdout"), readText(dir / "stderr"), dir};
}

void expectParts(const std::string& text, const std::vector<std::string>& parts) {
  for (const auto& p : parts)
    EXPECT_NE(text.find(p), std::string::npos) << "missing '" << p << "' in: " << text;
}

// Exit code 2, the message parts, and nothing run (no output folder).
void expectRefused(const StudyRun& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_FALSE(fs::exists(r.dir / "out_t")) << "a run started for a bad study";
  expectParts(r.err, parts);
}

// RFC 4180 records: what the plot script (Python's csv) reads.
std::vector<std::vector<std::string>> csvRecords(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted && c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
      rows.back().back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (!quoted && c == ',') {
      rows.back().emplace_back();
    } else if (!quoted && c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  if (rows.back() == std::vector<std::string>(1)) rows.pop_back();
  return rows;
}

}  // namespace

TEST(StudyInput, ShellCharactersInTheLabelReachThePlotAsText) {
  const fs::path injected = tlsph::testing::scratchPath("injected");
  fs::remove(injected);
  auto r = runStudy("injection", kHead + "error_label: \"x'; touch " + injected.string() +
                                     "; echo 'y\"\n" + families(family("a", setting("1"))));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(fs::exists(injected)) << "the error label ran as a shell command";
  // A plain apostrophe broke the shell's quoting: no plot.
  r = runStudy("apostrophe", kHead + "error_label: \"Young's error\"\n" +
                                 families(family("a", setting("1"))));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("the plot failed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(r.dir / "out_t" / "study.png"));
}

TEST(StudyInput, ReferencePointsAreCheckedBeforeTheFirstRun) {
  auto r = runStudy("reference_points",
                    kHead + families(family("a", setting("1"))) +
                        "reference_points:\n  - {label: paper, wall_time_s: -1, error: 0.1}\n");
  expectRefused(r, {"study.yaml:9:", "reference_points[0].wall_time_s", "found -1",
                    "expected a number > 0"});
}

TEST(StudyInput, SettingsThatShareARunFolderAreRefusedNamingBoth) {
  auto r = runStudy("same_label", kHead + families(family("a", setting("1") + setting("1"))));
  expectRefused(r, {"study.yaml:8:", "families[0].settings[1].label", "found '1'", "runs/a_1",
                    "family 'a', setting '1' (", "study.yaml:7:"});
  // "b" + "c_d" and "b_c" + "d" are both runs/b_c_d.
  r = runStudy("same_folder", kHead + families(family("b", setting("c_d")) +
                                               family("b_c", setting("d"))));
  expectRefused(r, {"study.yaml:10:", "families[1].settings[0].label", "found 'd'",
                    "runs/b_c_d", "family 'b', setting 'c_d' (", "study.yaml:7:"});
}

TEST(StudyInput, UnknownMetricStopsAfterTheFirstRunListingTheSummarysKeys) {
  std::string study = kHead + families(family("a", setting("1") + setting("2")));
  study.replace(study.find("energy_balance_error"), 20, "energy_balanse_error");
  auto r = runStudy("unknown_error_metric", study);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  expectParts(r.err, {"study.yaml:3:", "error_metric", "found 'mechanics.energy_balanse_error'",
                      "a / 1", "mechanics.energy_balance_error", "wall_time_s", "steps"});
  EXPECT_TRUE(fs::exists(r.dir / "out_t" / "runs" / "a_1"));
  EXPECT_FALSE(fs::exists(r.dir / "out_t" / "runs" / "a_2")) << "the study went on";
  EXPECT_FALSE(fs::exists(r.dir / "out_t" / "study.csv"));

  r = runStudy("unknown_metric", kHead + "metrics: \"steps,wal_time_s\"\n" +
                                     families(family("a", setting("1") + setting("2"))));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  expectParts(r.err, {"study.yaml:4:", "metrics", "found 'wal_time_s'", "wall_time_s"});
  EXPECT_FALSE(fs::exists(r.dir / "out_t" / "runs" / "a_2"));

  // The space after the comma is not part of the name.
  r = runStudy("spaced_metrics", kHead + "metrics: \"steps, wall_time_s\"\n" +
                                     families(family("a", setting("1"))));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = csvRecords(readText(r.dir / "out_t" / "study.csv"));
  ASSERT_EQ(rows.size(), 2u);
  const std::vector<std::string> head(rows[0].begin() + 5, rows[0].begin() + 8);
  EXPECT_EQ(head, (std::vector<std::string>{"mechanics.energy_balance_error", "steps",
                                            "wall_time_s"}));
  for (size_t i = 5; i < 8; ++i) EXPECT_FALSE(rows[1][i].empty()) << rows[0][i];
}

TEST(StudyInput, UnstableSettingIsRecordedAndTheStudyGoesOn) {
  // An infinite speed makes the step collapse to 0 at step 0 (a Courant number of 1e-30, used
  // before, is now refused at set-up: over 1e12 steps to time.end).
  const std::string settings =
      setting("1") + setting("2", "bodies[0].initial_velocity=[0,0,-1e200]") + setting("3");
  auto r = runStudy("unstable", kHead + families(family("a", settings)));
  EXPECT_EQ(r.exitCode, 4) << r.err;
  expectParts(r.err, {"study: a / 2: step 0", "time step collapsed", "a / 2"});
  EXPECT_EQ(r.out.find("study written"), std::string::npos) << r.out;
  const auto rows = csvRecords(readText(r.dir / "out_t" / "study.csv"));
  ASSERT_EQ(rows.size(), 4u);
  ASSERT_EQ(rows[0].back(), "status");
  for (const auto& row : rows) ASSERT_EQ(row.size(), rows[0].size());
  EXPECT_EQ(rows[1].back(), "completed");
  EXPECT_EQ(rows[2].back().rfind("unstable: step 0", 0), 0u) << rows[2].back();
  EXPECT_EQ(rows[2][2], rows[1][2]);  // particles, steps and wall time from its summary.json
  EXPECT_EQ(rows[2][3], "0");
  EXPECT_FALSE(rows[2][4].empty());
  EXPECT_TRUE(rows[2][5].empty()) << "a metric of an unstable run";
  EXPECT_EQ(rows[3].back(), "completed");
  EXPECT_TRUE(fs::exists(r.dir / "out_t" / "runs" / "a_3" / "summary.json"));
  EXPECT_TRUE(fs::exists(r.dir / "out_t" / "study.png"));
}

TEST(StudyInput, EmptyNamesAndSettingListsAreRefused) {
  expectRefused(runStudy("empty_family", kHead + families(family("\"\"", setting("1")))),
                {"study.yaml:5:", "families[0].name", "found an empty value"});
  expectRefused(runStudy("empty_label", kHead + families(family("a", setting("\"\"")))),
                {"study.yaml:7:", "families[0].settings[0].label", "found an empty value"});
  // Beside a family that has settings (with none at all the study was refused already).
  expectRefused(runStudy("empty_settings", kHead + families("  - {name: a, settings: []}\n" +
                                                            family("b", setting("1")))),
                {"study.yaml:5:", "families[0].settings", "found an empty list"});
}

TEST(StudyInput, LabelsWithQuotesCommasAndLineBreaksStayOneCell) {
  auto r = runStudy("csv_quoting",
                    kHead + families(family("a", setting("'a\"b,c'") + setting("\"d\\ne\""))));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto rows = csvRecords(readText(r.dir / "out_t" / "study.csv"));
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  EXPECT_EQ(rows[1][1], "a\"b,c");
  EXPECT_EQ(rows[2][1], "d\ne");
}

TEST(StudyInput, StudyWrittenIsNotPrintedWhenTheStudyFails) {
  std::string study = kHead + families(family("a", setting("1")));
  study.replace(study.find("case.yaml"), 9, "no_such_case.yaml");
  auto r = runStudy("failed_prefix", study);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  expectParts(r.err, {"no_such_case.yaml: cannot open the case file"});
  EXPECT_EQ(r.out.find("study written"), std::string::npos) << r.out;
}

TEST(StudyInput, MissingStudyFileIsCalledAStudyFile) {
  const fs::path missing = tlsph::testing::scratchPath("no_such_folder") / "study.yaml";
  auto r = runStudy("missing_study", "", "", missing);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  expectParts(r.err, {missing.string() + ": cannot open the study file"});
  EXPECT_EQ(r.err.find("case file"), std::string::npos) << r.err;
}

TEST(StudyInput, OverrideErrorNamesTheSettingsSetKey) {
  auto r = runStudy("bad_override",
                    kHead + families(family("a", setting("1") +
                                                     setting("2", "materials[0].density=-1"))));
  expectRefused(r, {"study.yaml:8:", "families[0].settings[1].set: ",
                    "--set materials[0].density", "found -1", "expected a number > 0"});
}

TEST(StudyInput, OutputFolderMustBeOneOfItsOwn) {
  std::string study = kHead + families(family("a", setting("1")));
  auto withOutput = [&study](const std::string& output) {
    std::string s = study;
    return s.replace(s.find("out_t"), 5, output);
  };
  auto r = runStudy("empty_output", withOutput("\"\""));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  expectParts(r.err, {"study.yaml:2:", "output", "found an empty value"});
  EXPECT_FALSE(fs::exists(r.dir / "study.csv"));
  EXPECT_FALSE(fs::exists(r.dir / "runs"));

  r = runStudy("study_folder", withOutput("."));
  EXPECT_EQ(r.exitCode, 2) << r.err;
  expectParts(r.err, {"study.yaml:2:", "output", "found '.', the study file's own folder"});
  EXPECT_FALSE(fs::exists(r.dir / "runs"));

  // The study in a folder below the case's, its output the case's folder.
  study.replace(study.find("case.yaml"), 9, "../case.yaml");
  r = runStudy("case_folder", withOutput(".."), "studies");
  EXPECT_EQ(r.exitCode, 2) << r.err;
  expectParts(r.err, {"study.yaml:2:", "output", "found '..', the case file's own folder"});
  EXPECT_FALSE(fs::exists(r.dir / "runs"));

  // Another folder above the study's is still a folder of its own.
  r = runStudy("parent_output", withOutput("../out_t"), "studies");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::exists(r.dir / "out_t" / "study.csv"));
}

TEST(StudyInput, CaseErrorIsNotPutDownToASetting) {
  // The case is checked on its own before the settings' overrides.
  const fs::path dir = tlsph::testing::scratchPath("case_error");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string broken = kCase;
  broken.replace(broken.find("density: 7800"), 13, "density: -7800");
  std::ofstream(dir / "case.yaml") << broken;
  std::ofstream(dir / "study.yaml") << kHead + families(family("a", setting("1")));
  const std::string cmd = std::string(TLSPH_BINARY) + " study " + (dir / "study.yaml").string() +
                          " > /dev/null 2> " + (dir / "stderr").string();
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  const std::string err = readText(dir / "stderr");
  expectParts(err, {"case.yaml:3:", "materials[0].density", "found -7800"});
  EXPECT_EQ(err.find("settings[0].set"), std::string::npos) << err;
}

TEST(StudyInput, ForeignRunFolderIsFoundBeforeTheFirstRun) {
  // out_t/runs/a_3 holds a file tlsph did not write: the third run would refuse to replace it,
  // after the first two had run.
  const fs::path dir = tlsph::testing::scratchPath("foreign_run_folder");
  fs::remove_all(dir);
  fs::create_directories(dir / "out_t" / "runs" / "a_3");
  std::ofstream(dir / "out_t" / "runs" / "a_3" / "notes.txt") << "mine";
  std::ofstream(dir / "case.yaml") << kCase;
  std::ofstream(dir / "study.yaml")
      << kHead + families(family("a", setting("1") + setting("2") + setting("3")));
  const std::string cmd = std::string(TLSPH_BINARY) + " study " + (dir / "study.yaml").string() +
                          " > /dev/null 2> " + (dir / "stderr").string();
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  expectParts(readText(dir / "stderr"),
              {"study.yaml:9:", "families[0].settings[2].label", "runs/a_3",
               "replaces only a folder tlsph wrote"});
  EXPECT_FALSE(fs::exists(dir / "out_t" / "runs" / "a_1")) << "a run started";
  EXPECT_TRUE(fs::exists(dir / "out_t" / "runs" / "a_3" / "notes.txt"));
}

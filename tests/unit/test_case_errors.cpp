// Bad input: every class of case-file error stops `tlsph run` with exit code 2, a message that
// names file:line:column, the key, what was found and what was expected, and writes nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct CliResult {
  int exitCode;
  std::string err;
  bool wroteOutput;
};

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("tlsph_case_errors_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

CliResult runCase(const std::string& name, const std::string& yaml, const std::string& args = "") {
  const fs::path dir = scratch();
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << yaml;
  const fs::path out = dir / (name + "_out");
  fs::remove_all(out);
  const fs::path errFile = dir / (name + ".err");
  const std::string cmd = std::string(TLSPH_BINARY) + " run " + file.string() + " -o " +
                          out.string() + " -q " + args + " 2> " + errFile.string() + " > /dev/null";
  const int status = std::system(cmd.c_str());
  std::ifstream in(errFile);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WEXITSTATUS(status), ss.str(), fs::exists(out)};
}

// A valid case up to the point where each test breaks one thing.
std::string validCase(const std::string& density = "7800", const std::string& extraBody = "",
                      const std::string& time = "time: {end: 1.0e-6}\n") {
  return "materials:\n"
         "  - name: steel\n"
         "    density: " + density + "\n"
         "bodies:\n"
         "  - name: block\n"
         "    material: steel\n"
         "    geometry: {type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}\n"
         "    spacing: 0.5e-3\n" + extraBody +
         "modules:\n"
         "  not-a-module-yet: {}\n" + time;
}

void expectError(const CliResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_FALSE(r.wroteOutput) << "an output folder was created for a bad case";
  for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << "missing '" << p << "' in: " << r.err;
}

}  // namespace

TEST(CaseErrors, ImpossibleValueNamesFileLineKeyFoundExpected) {
  auto r = runCase("negative_density", validCase("-7800"));
  expectError(r, {"negative_density.yaml:3:14", "materials[0].density", "found -7800",
                  "expected a number > 0 (kg/m^3)"});
}

TEST(CaseErrors, WrongType) {
  auto r = runCase("wrong_type", validCase("heavy"));
  expectError(r, {"wrong_type.yaml:3:14", "materials[0].density", "found heavy", "expected a number"});
}

TEST(CaseErrors, UnknownKey) {
  auto r = runCase("unknown_key", validCase("7800", "    spacingg: 1\n"));
  expectError(r, {"unknown_key.yaml:9:", "bodies[0].spacingg", "unknown key 'spacingg'", "spacing"});
}

TEST(CaseErrors, MissingKey) {
  auto r = runCase("missing_key", "materials:\n  - name: steel\nbodies: []\nmodules: {}\ntime: {end: 1}\n");
  expectError(r, {"missing_key.yaml:2:", "materials[0]", "missing required key 'density'"});
}

TEST(CaseErrors, UnknownTypeName) {
  std::string c = validCase();
  c.replace(c.find("type: box"), 9, "type: cube");
  auto r = runCase("unknown_type", c);
  expectError(r, {"unknown_type.yaml:7:", "bodies[0].geometry.type", "found 'cube'", "box", "cylinder"});
}

TEST(CaseErrors, UnknownModule) {
  auto r = runCase("unknown_module", validCase());
  expectError(r, {"unknown_module.yaml:10:", "not-a-module-yet", "unknown key"});
}

TEST(CaseErrors, InconsistentUnits) {
  std::string c = validCase("{value: 7.8, unit: MPa}");
  auto r = runCase("inconsistent_units", c);
  expectError(r, {"inconsistent_units.yaml:3:", "materials[0].density", "unit 'MPa'", "kg/m^3"});
}

TEST(CaseErrors, UnitConversionIsAccepted) {
  // 0.5 mm spacing written in mm gives the same plan as 0.5e-3 m: only the module is missing.
  std::string c = validCase();
  c.replace(c.find("spacing: 0.5e-3"), 15, "spacing: {value: 0.5, unit: mm}");
  auto r = runCase("mm_units", c);
  EXPECT_EQ(r.err.find("spacing"), std::string::npos) << r.err;
}

TEST(CaseErrors, YamlSyntaxError) {
  auto r = runCase("syntax", "materials: [\n  - name: x\n");
  expectError(r, {"syntax.yaml:", "YAML syntax error"});
}

TEST(CaseErrors, CommandLineOverrideIsValidatedToo) {
  auto r = runCase("override", validCase(), "--set materials[0].density=-1");
  expectError(r, {"--set materials[0].density", "found -1", "expected a number > 0"});
}

TEST(CaseErrors, OverrideOfMissingListElement) {
  auto r = runCase("override_index", validCase(), "--set bodies[3].spacing=1");
  expectError(r, {"--set bodies[3].spacing", "no element 3"});
}

TEST(CaseErrors, MaterialReferenceMustExist) {
  std::string c = validCase();
  c.replace(c.find("material: steel"), 15, "material: stell");
  auto r = runCase("material_ref", c);
  expectError(r, {"material_ref.yaml:6:", "bodies[0].material", "found 'stell'", "steel"});
}

TEST(CaseErrors, EmptyParticleSetRegion) {
  auto r = runCase("empty_set", validCase("7800",
      "    sets:\n      - {name: far, region: {type: box, min: [1, 1, 1], max: [2, 2, 2]}}\n"));
  expectError(r, {"empty_set.yaml:", "bodies[0].sets[0].region", "containing no particle"});
}

TEST(CaseErrors, ToolInsideBodyAtStart) {
  std::string c = validCase();
  c.insert(c.find("modules:"),
           "tools:\n  - {type: plane, name: wall, point: [0, 0, 1.0e-3], normal: [0, 0, 1]}\n");
  auto r = runCase("tool_inside", c);
  expectError(r, {"tool_inside.yaml:", "tools[0]", "overlapping particle", "outside the bodies"});
}

TEST(CaseErrors, PoissonRatioOutOfRangeIsRejectedByTheObjectThatReadsIt) {
  // Poisson ratio >= 0.5 is impossible for an isotropic solid (infinite bulk modulus).
  std::string c = validCase("7800\n    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.5}");
  c.replace(c.find("not-a-module-yet"), 16, "mechanics");
  auto r = runCase("poisson", c);
  expectError(r, {"poisson.yaml:", "poisson_ratio", "found 0.5", "< 0.5"});
}

TEST(CaseErrors, ParticleFileWithNaN) {
  const fs::path dir = scratch();
  std::ofstream(dir / "nan_particles.csv") << "x,y,z\n0,0,0\n0.001,nan,0\n";
  std::string c = validCase();
  c.replace(c.find("{type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}"),
            58, "{type: file, path: nan_particles.csv}");
  auto r = runCase("nan_file", c);
  expectError(r, {"nan_particles.csv:3", "column y", "found 'nan'", "finite number"});
}

TEST(CaseErrors, ParticleFileWithDuplicates) {
  const fs::path dir = scratch();
  std::ofstream(dir / "dup_particles.csv") << "x,y,z\n0,0,0\n0.001,0,0\n0.001,0,0\n";
  std::string c = validCase();
  c.replace(c.find("{type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}"),
            58, "{type: file, path: dup_particles.csv}");
  auto r = runCase("dup_file", c);
  expectError(r, {"dup_file.yaml:", "bodies[0].geometry", "duplicate or overlapping"});
}

TEST(CaseErrors, EndTimeBeforeStart) {
  std::string c = validCase("7800\n    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}",
                            "", "time: {start: 2.0e-6, end: 1.0e-6}\n");
  c.replace(c.find("not-a-module-yet"), 16, "mechanics");
  auto r = runCase("end_before_start", c);
  expectError(r, {"end_before_start.yaml:", "time.end", "an end time after the start time"});
}

TEST(CaseErrors, ExistingOutputFolderIsNotOverwritten) {
  std::string c = validCase("7800\n    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}");
  c.replace(c.find("not-a-module-yet"), 16, "mechanics");
  const fs::path dir = scratch();
  const fs::path out = dir / "occupied_out";
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "a previous run";
  std::ofstream(dir / "occupied.yaml") << c;
  const std::string cmd = std::string(TLSPH_BINARY) + " run " + (dir / "occupied.yaml").string() +
                          " -o " + out.string() + " -q 2> " + (dir / "occupied.err").string();
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  std::stringstream err;
  err << std::ifstream(dir / "occupied.err").rdbuf();
  EXPECT_NE(err.str().find("--overwrite"), std::string::npos) << err.str();
  EXPECT_TRUE(fs::exists(out / "keep.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator{}), 1);
}

TEST(CaseErrors, MissingCaseFile) {
  const std::string cmd = std::string(TLSPH_BINARY) + " run /nonexistent/case.yaml -q 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
}

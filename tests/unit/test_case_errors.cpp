// Bad input: every class of case-file error stops `tlsph run` with exit code 2, a message that
// names file:line:column, the key, what was found and what was expected, and writes nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "history_column.hpp"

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

// The file's particle distance and volumes must fit the body's spacing (spacing 0.5 mm in
// validCase): a lattice at 0.25 mm without volumes gave each particle 8x its volume and ran, and
// volumes in mm^3 made the step collapse with a hint about compression.
TEST(CaseErrors, ParticleFileMustFitTheBodysSpacing) {
  const fs::path dir = scratch();
  std::ofstream lattice(dir / "lattice_025mm.csv"), mm3(dir / "volumes_mm3.csv");
  lattice << "x,y,z\n";
  mm3 << "x,y,z,volume\n";
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) {
        lattice << i * 0.25e-3 << "," << j * 0.25e-3 << "," << k * 0.25e-3 << "\n";
        mm3 << i * 0.5e-3 << "," << j * 0.5e-3 << "," << k * 0.5e-3 << ",0.125\n";
      }
  lattice.close();
  mm3.close();
  auto withFile = [](const std::string& file) {
    std::string c = validCase();
    c.replace(c.find("{type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}"), 58,
              "{type: file, path: " + file + "}");
    return c;
  };
  expectError(runCase("file_spacing", withFile("lattice_025mm.csv")),
              {"file_spacing.yaml:", "bodies[0].geometry.path", "lattice_025mm.csv",
               "median nearest-neighbour distance is 0.00025 m, but the body's spacing is 0.0005 m",
               "the file has no volumes"});
  expectError(runCase("file_volumes", withFile("volumes_mm3.csv")),
              {"file_volumes.yaml:", "bodies[0].geometry.path", "volumes_mm3.csv",
               "the median particle volume is 0.125 m^3, expected about spacing^3 = 1.25e-10 m^3"});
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

// ---- found by an audit of 190 bad inputs (session 21) ------------------------------------------

// validCase() with a real mechanics module in place of its unknown one ('not-a-module-yet', which
// stops the reading at the modules section), for the checks made after the modules are built.
std::string mechanicsCase(const std::string& extraBody = "", const std::string& mechanics = "{}") {
  std::string c = validCase("7800\n    elastic: {youngs_modulus: 200.0e+9, poisson_ratio: 0.3}",
                            extraBody);
  c.replace(c.find("not-a-module-yet: {}"), 20, "mechanics: " + mechanics);
  return c;
}

TEST(CaseErrors, RepeatedKeyIsRefusedAtItsSecondLine) {
  // yaml-cpp keeps both and reads the first: the second value would be ignored silently.
  auto r = runCase("repeated_key", validCase("7800", "    spacing: 1.0e-3\n"));
  expectError(r, {"repeated_key.yaml:9:5", "bodies[0].spacing", "a second time"});
}

TEST(CaseErrors, UnknownKeyWithABlockValueIsReportedAtTheKey) {
  auto r = runCase("unknown_block", validCase("7800", "    sets_typo:\n      - {name: a}\n"));
  expectError(r, {"unknown_block.yaml:9:5", "bodies[0].sets_typo", "unknown key"});
}

TEST(CaseErrors, EmptyRequiredValueIsCalledEmptyNotMissing) {
  auto r = runCase("empty_value", validCase("~"));
  expectError(r, {"empty_value.yaml:3:14", "materials[0].density", "found an empty value",
                  "expected a number > 0"});
}

TEST(CaseErrors, OverrideWithAMistypedPathNamesTheOverride) {
  auto r = runCase("override_typo", validCase(), "--set tim.end=1");
  expectError(r, {"--set tim.end", "unknown key 'tim'"});
}

TEST(CaseErrors, CaseFileThatIsADirectory) {
  const fs::path dir = scratch() / "a_directory.yaml";
  fs::create_directories(dir);
  const fs::path err = scratch() / "a_directory.err";
  const std::string cmd = std::string(TLSPH_BINARY) + " run " + dir.string() + " -o " +
                          (scratch() / "a_directory_out").string() + " -q 2> " + err.string();
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 2);
  std::stringstream ss;
  ss << std::ifstream(err).rdbuf();
  EXPECT_NE(ss.str().find("found a directory, expected a case file"), std::string::npos)
      << ss.str();
}

TEST(CaseErrors, NamesThatWouldEscapeOrBreakOutputsAreRefused) {
  // Body names become frame file names, tool and boundary-condition names history columns.
  std::string c = validCase();
  c.replace(c.find("name: block"), 11, "name: ../../escaped");
  expectError(runCase("name_slash", c), {"name_slash.yaml:5:", "bodies[0].name",
                                         "found '../../escaped'", "a name without '/'"});
  c = mechanicsCase("    sets:\n      - {name: top, region: {type: box, min: [-1, -1, 1.5e-3], "
                    "max: [1, 1, 1]}}\n",
                    "{boundary_conditions: [{name: 'top,die', body: block, set: top, vz: -1}]}");
  expectError(runCase("name_comma", c),
              {"name_comma.yaml:", "boundary_conditions[0].name", "found 'top,die'"});
  c = validCase();
  c.replace(c.find("name: block"), 11, "name: ''");
  expectError(runCase("name_empty", c), {"name_empty.yaml:5:", "bodies[0].name", "found ''"});
}

TEST(CaseErrors, RepeatedSetName) {
  auto r = runCase("repeated_set", validCase("7800",
      "    sets:\n      - {name: s, region: {type: box, min: [-1, -1, -1], max: [1, 1, 1.0e-3]}}\n"
      "      - {name: s, region: {type: box, min: [-1, -1, 1.0e-3], max: [1, 1, 1]}}\n"));
  expectError(r, {"repeated_set.yaml:11:", "bodies[0].sets[1].name", "found 's' again"});
}

TEST(CaseErrors, ZeroDirectionOfAMetricAxis) {
  std::string c = mechanicsCase();
  c += "metrics:\n  - {type: taylor-impact, body: block, initial_length: 2.0e-3, "
       "axis: [0, 0, 0]}\n";
  expectError(runCase("zero_axis", c),
              {"zero_axis.yaml:", "metrics[0].axis", "a non-zero direction"});
}

// A direction of any non-zero length is that direction: [0, 0, 1e200] overflowed to a zero
// axis when normalised (the message blamed the body), [0, 0, 1e-200] was refused as zero.
TEST(CaseErrors, DirectionOfAnyNonZeroLengthIsAccepted) {
  for (const std::string z : {"1.0e+200", "1.0e-200"}) {
    const std::string c = mechanicsCase() +
                          "metrics:\n  - {type: taylor-impact, body: block, initial_length: "
                          "2.0e-3, axis: [0, 0, " + z + "]}\n";
    const CliResult r = runCase("long_axis", c);
    EXPECT_EQ(r.exitCode, 0) << z << ": " << r.err;
  }
}

TEST(CaseErrors, ConflictingVelocityConditionsOnOverlappingSets) {
  // Two entries prescribing vz on the same particles with different values: the later one
  // used to win silently, and the earlier one's reaction force read zero.
  const std::string sets = "    sets:\n      - {name: top, region: "
                           "{type: box, min: [-1, -1, 1.5e-3], max: [1, 1, 1]}}\n";
  auto r = runCase("bc_conflict", mechanicsCase(sets,
      "{boundary_conditions: [{name: die, body: block, set: top, vz: -1}, "
      "{name: held, body: block, set: top, fixed: true}]}"));
  expectError(r, {"bc_conflict.yaml:", "boundary_conditions[1].name", "'held' prescribing vz = 0",
                  "where 'die' prescribes -1 m/s", "agree where their sets overlap"});
  // Agreeing values on the overlap are fine (a corner in two sets, say).
  auto ok = runCase("bc_agree", mechanicsCase(sets,
      "{boundary_conditions: [{name: die, body: block, set: top, vz: -1}, "
      "{name: also, body: block, set: all, vz: -1}]}"));
  EXPECT_EQ(ok.exitCode, 0) << ok.err;
}

TEST(CaseErrors, RepeatedExchange) {
  std::string c = mechanicsCase();
  c.replace(c.find("time:"), 5,
            "coupling: {exchanges: [{type: plastic-heating}, {type: plastic-heating}]}\ntime:");
  expectError(runCase("repeated_exchange", c),
              {"repeated_exchange.yaml:", "coupling.exchanges[1].type",
               "found 'plastic-heating' a second time", "each exchange once"});
}

TEST(CaseErrors, TextThatIsNotUtf8) {
  // summary.json takes the title; its writer refused the bytes only after the whole run. An
  // overlong form of '/' (C0 AF) too, which a check of the byte pattern alone lets through.
  auto r = runCase("bad_utf8", "title: \"rod \xff\xfe\"\n" + validCase());
  expectError(r, {"bad_utf8.yaml:1:", "title", "not valid UTF-8"});
  r = runCase("overlong_utf8", "title: \"rod \xc0\xaf\"\n" + validCase());
  expectError(r, {"overlong_utf8.yaml:1:", "title", "not valid UTF-8"});
}

TEST(CaseErrors, UnknownKeyInsideASetValueNamesTheSet) {
  auto r = runCase("override_map", mechanicsCase(), "--set 'output={frames: false, framez: 1}'");
  expectError(r, {"--set output", "output.framez", "unknown key 'framez'"});
}

// A copper slab with a thermal module whose section's lines are `thermal` (a set 'left' too).
std::string thermalCase(const std::string& thermal) {
  return "materials:\n"
         "  - {name: copper, density: 8960, thermal: {conductivity: 401.0, specific_heat: 385.0}}\n"
         "bodies:\n"
         "  - name: slab\n"
         "    material: copper\n"
         "    geometry: {type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}\n"
         "    spacing: 0.5e-3\n"
         "    sets:\n"
         "      - {name: left, region: {type: box, min: [-1, -1, -1], max: [0.5e-3, 1, 1]}}\n"
         "modules:\n"
         "  thermal:\n" + thermal +
         "coupling: {window: 1.0e-3}\n"
         "time: {end: 1.0e-3}\n";
}

// A flux or convection `facing` a direction none of its set's faces looks towards loads nothing:
// refused, naming the key and the set. The set 'left' is the face x = 0, outward -x.
TEST(CaseErrors, FacingThatNoFaceOfTheSetLooksTowardsIsRefused) {
  expectError(runCase("facing_none", thermalCase(
                  "    boundary_conditions:\n"
                  "      - {type: flux, set: left, value: 1.0e+5, facing: [1, 0, 0]}\n")),
              {"facing_none.yaml:13:", "boundary_conditions[0].facing",
               "found [1, 0, 0]: no face of set 'left' of body 'slab' looks within 45 degrees "
               "of it (the closest 90 degrees off)",
               "a direction within facing_angle of the outward normal of the faces to load"});
  const CliResult r = runCase("facing_ok", thermalCase(
      "    boundary_conditions:\n"
      "      - {type: flux, set: left, value: 1.0e+5, facing: [-1, 0, 0]}\n"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

// The built-in set names are refused for a body's own sets: a set named 'surface' silently
// became the default set of every flux and convection condition.
TEST(CaseErrors, BuiltInSetNamesAreRefused) {
  for (const std::string name : {"all", "surface"}) {
    const std::string c = validCase(
        "7800", "    sets:\n      - {name: " + name +
                    ", region: {type: box, min: [-1, -1, -1], max: [0.5e-3, 1, 1]}}\n");
    expectError(runCase("set_" + name, c),
                {"set_" + name + ".yaml:", "bodies[0].sets[0].name", "found '" + name + "'",
                 "another name ('" + name + "' is"});
  }
}

// Initial velocities of overlapping sets must agree where they overlap: the last entry won, so
// the order of the list decided the impact energy (as for the temperature conditions below).
TEST(CaseErrors, BodyListedTwiceForAModule) {
  // It was a set-up error (exit 3) about fields declared twice, naming no key.
  expectError(runCase("body_twice", mechanicsCase("", "{bodies: \"block,block\"}")),
              {"body_twice.yaml:", "modules.mechanics.bodies", "found 'block' twice",
               "each body once"});
}

TEST(CaseErrors, ConflictingInitialVelocitiesOnOverlappingSets) {
  const std::string sets =
      "    sets:\n      - {name: left, region: {type: box, min: [-1, -1, -1], max: [0.5e-3, 1, 1]}}\n";
  const std::string c = mechanicsCase(
      sets, "\n    initial_velocity:\n"
            "      - {body: block, set: left, velocity: [0, 0, 1]}\n"
            "      - {body: block, set: all, velocity: [0, 0, 2]}\n");
  expectError(runCase("velocity_conflict", c),
              {"velocity_conflict.yaml:", "modules.mechanics.initial_velocity[1].velocity",
               "found [0 0 2] m/s at particle", "where modules.mechanics.initial_velocity[0] "
               "(set 'left') gives [0 0 1] m/s", "agree where their sets overlap"});
}

TEST(CaseErrors, ConflictingTemperatureConditionsOnOverlappingSets) {
  const std::string c = thermalCase(
      "    boundary_conditions:\n"
      "      - {type: temperature, set: left, value: 300.0}\n"
      "      - {type: temperature, set: all, value: 400.0}\n");
  expectError(runCase("thermal_bc_conflict", c),
              {"thermal_bc_conflict.yaml:14:", "boundary_conditions[1].value",
               "found 400 K at particle", "the temperature condition on set 'left' holds at 300 K",
               "agree where their sets overlap"});
}

// Two copper blocks, one on the other, and a steel one without thermal properties, with the
// thermal module's boundary conditions `bcs`.
std::string bodyContactCase(const std::string& bcs) {
  return "materials:\n"
         "  - {name: copper, density: 8960, thermal: {conductivity: 401.0, specific_heat: 385.0}}\n"
         "  - {name: steel, density: 7800}\n"
         "bodies:\n"
         "  - {name: lower, material: copper, spacing: 0.5e-3,\n"
         "     geometry: {type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 1.0e-3]}}\n"
         "  - {name: upper, material: copper, spacing: 0.5e-3,\n"
         "     geometry: {type: box, min: [0, 0, 1.0e-3], max: [2.0e-3, 2.0e-3, 2.0e-3]}}\n"
         "  - {name: anvil, material: steel, spacing: 0.5e-3,\n"
         "     geometry: {type: box, min: [0, 0, -1.0e-3], max: [2.0e-3, 2.0e-3, 0]}}\n"
         "modules:\n"
         "  thermal:\n"
         "    boundary_conditions:\n" + bcs +
         "coupling: {window: 1.0e-3}\n"
         "time: {end: 1.0e-3}\n";
}

// A body contact names two different thermal bodies, once per pair: a body's contact with
// itself is not modelled, a second entry would double the conductance silently, and a body
// without thermal properties has no temperature to exchange.
TEST(CaseErrors, BodyContactNamesTwoThermalBodiesOnce) {
  auto entry = [](const std::string& body, const std::string& other, const std::string& h) {
    return "      - {type: body_contact, body: " + body + ", other_body: " + other +
           ", conductance: " + h + "}\n";
  };
  expectError(runCase("contact_self", bodyContactCase(entry("upper", "upper", "1e4"))),
              {"contact_self.yaml:14:", "boundary_conditions[0].other_body",
               "found 'upper', the same body as `body`", "a different body"});
  expectError(
      runCase("contact_twice", bodyContactCase(entry("upper", "lower", "1e4") +
                                               entry("lower", "upper", "1e3"))),
      {"contact_twice.yaml:15:", "boundary_conditions[1].other_body",
       "whose contact with 'lower' an earlier entry sets", "one body_contact entry per pair"});
  expectError(runCase("contact_cold", bodyContactCase(entry("lower", "anvil", "1e4"))),
              {"contact_cold.yaml:14:", "boundary_conditions[0].other_body",
               "found 'anvil' (its material has no thermal: section)",
               "a body with thermal properties"});
}

// A run from a case file gives a cylinder the area of its shape (the Morton renumbering of the
// fill lost the shape's normal once, and with it the projection of the faces: about 1.18x).
// R 1 mm, 2 mm long, at 0.1 mm: within 0.5 %, as test_surface_area at 10 cells per radius.
TEST(CaseErrors, CylinderRunReportsTheAreaOfItsShape) {
  std::string c = thermalCase("    boundary_conditions:\n"
                              "      - {type: convection, h: 10, ambient: 300}\n");
  const std::string box = "{type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}";
  c.replace(c.find(box), box.size(),
            "{type: cylinder, base: [0, 0, 0], axis: [0, 0, 1], radius: 1.0e-3, "
            "length: 2.0e-3}");
  c.replace(c.find("spacing: 0.5e-3"), 15, "spacing: 0.1e-3");
  const auto r = runCase("cylinder_area", c);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(scratch() / "cylinder_area_out" / "summary.json");
  const auto body = nlohmann::json::parse(in)["thermal"]["bodies"]["slab"];
  const double R = 1e-3, L = 2e-3, exact = 2 * std::numbers::pi * R * (L + R);
  EXPECT_TRUE(body["surface_from_lattice"].get<bool>());
  EXPECT_NEAR(body["surface_area_m2"].get<double>(), exact, 5e-3 * exact);
}

// Every boundary condition has a heat column (J) and a rate column (W, over the last window) in
// history.csv, labelled <type>_<body>_<set> and numbered where two would share a label; the
// last row is the summary's heat_balance; the balance closes (a face held at 400 K heating
// the slab at 293.15 K, two convections on its surface; on these 4 spacings the face held at
// 400 K stopped the run as out of range until session 28, see ThermalSlab.ThinBody...).
TEST(CaseErrors, HistoryHasEachConditionsHeatAndTheSummaryItsBalance) {
  const auto r = runCase("heat_columns", thermalCase(
      "    boundary_conditions:\n"
      "      - {type: temperature, set: left, value: 400.0}\n"
      "      - {type: convection, h: 500, ambient: 300}\n"
      "      - {type: convection, h: 100, ambient: 350}\n"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto out = scratch() / "heat_columns_out";
  std::ifstream in(out / "summary.json");
  const auto balance = nlohmann::json::parse(in)["thermal"]["heat_balance"];
  const char* labels[] = {"temperature_slab_left", "convection_slab_surface",
                          "convection_slab_surface_2"};
  for (int c = 0; c < 3; ++c) {
    const auto& entry = balance["conditions"][c];
    EXPECT_EQ(entry["label"], labels[c]);
    const auto heat = tlsph::testing::historyColumn(out, std::string("heat_") + labels[c] + " [J]");
    const auto rate =
        tlsph::testing::historyColumn(out, std::string("heat_rate_") + labels[c] + " [W]");
    ASSERT_FALSE(heat.empty());
    ASSERT_EQ(rate.size(), heat.size());
    EXPECT_NEAR(heat.back(), entry["heat_J"].get<double>(), 1e-12 * std::abs(heat.back()));
    // One window of 1 ms: its mean rate is the heat over the window.
    EXPECT_NEAR(rate.back() * 1e-3, heat.back(), 1e-12 * std::abs(heat.back()));
    EXPECT_EQ(rate.back(), entry["last_window_heat_rate_W"].get<double>());
  }
  EXPECT_GT(balance["conditions"][0]["heat_J"].get<double>(), 0.0);  // the held face heats
  EXPECT_GT(balance["conditions"][2]["heat_J"].get<double>(), 0.0);  // the 350 K ambient too
  const auto& slab = balance["bodies"]["slab"];
  EXPECT_LT(slab["relative_residual"].get<double>(), 1e-11);
  EXPECT_GT(slab["enthalpy_change_J"].get<double>(), 0.0);
}

// The valid contact runs and reports its area: the blocks' 2 x 2 mm face.
TEST(CaseErrors, BodyContactRunsAndReportsItsArea) {
  const auto r = runCase("contact_ok", bodyContactCase(
      "      - {type: body_contact, body: upper, other_body: lower, conductance: 1e4}\n"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(scratch() / "contact_ok_out" / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& contact = summary["thermal"]["body_contacts"][0];
  EXPECT_EQ(contact["bodies"][0], "upper");
  EXPECT_NEAR(contact["area_m2"].get<double>(), 4e-6, 0.01 * 4e-6);
}

// An ARKODE failure is an instability like the others: it names the run's step, the particle
// (the fastest-changing temperature at the time ARKODE reached) and, for too much work, the
// steps against the explicit limit that explain it. A 100-limit window with max_steps 2.
TEST(CaseErrors, ArkodeFailureNamesTheStepTheParticleAndTheStepsItTook) {
  std::string c = thermalCase(
      "    integrator: {type: arkode-erk, max_steps: 2}\n"
      "    boundary_conditions:\n"
      "      - {type: temperature, set: left, value: 400.0}\n");
  c = c.substr(0, c.find("coupling:")) + "coupling: {window: 0.1}\ntime: {end: 0.1}\n";
  const CliResult r = runCase("arkode_failure", c);
  EXPECT_EQ(r.exitCode, 4) << r.err;
  for (const std::string part :
       {"thermal: at step 0 (t = 0 s) arkode-erk: ERKStepEvolve failed with ARK_TOO_MUCH_WORK",
        "in the window [0, 0.1] s", "the fastest-changing temperature there is particle ",
        "of body 'slab'", "K, dT/dt = ", "The 2 steps (max_steps) averaged",
        "the explicit stability limit is", "use an implicit integrator (arkode-dirk)"})
    EXPECT_NE(r.err.find(part), std::string::npos) << "missing '" << part << "' in: " << r.err;
  EXPECT_EQ(r.err.find(".."), std::string::npos) << r.err;
}

// Runs `yaml` to its end with a checkpoint, then `tlsph run --restart` of the checkpoint that
// `prepare` returns (by default the run's own; it may first change the output folder) with
// `restartArgs`; the restart's exit code and stderr, and whether it rewrote summary.json.
CliResult runThenRestart(const std::string& name, const std::string& yaml,
                         const std::string& restartArgs = "",
                         const std::function<fs::path(const fs::path& out)>& prepare = {}) {
  const fs::path dir = scratch();
  const fs::path out = dir / (name + "_out");
  fs::remove_all(out);
  std::ofstream(dir / (name + ".yaml")) << yaml;
  const std::string run = std::string(TLSPH_BINARY) + " run " + (dir / (name + ".yaml")).string();
  EXPECT_EQ(WEXITSTATUS(std::system((run + " -o " + out.string() + " -q > /dev/null").c_str())), 0);
  EXPECT_TRUE(fs::exists(out / "checkpoint.h5"));
  const auto written = fs::last_write_time(out / "summary.json");
  const fs::path checkpoint = prepare ? prepare(out) : out / "checkpoint.h5";
  const fs::path err = dir / (name + ".err");
  const std::string again = run + " --restart " + checkpoint.string() + " " + restartArgs +
                            " -q 2> " + err.string() + " > /dev/null";
  const int status = std::system(again.c_str());
  std::stringstream ss;
  ss << std::ifstream(err).rdbuf();
  return {WEXITSTATUS(status), ss.str(), fs::last_write_time(out / "summary.json") != written};
}

TEST(CaseErrors, RestartOfAFinishedRun) {
  // The run is at time.end already: a restart would do nothing but rewrite summary.json.
  expectError(runThenRestart("finished", mechanicsCase()), {"where the run is finished"});
}

TEST(CaseErrors, SecondYamlDocumentIsRefused) {
  // yaml-cpp's LoadFile reads the first document only: the rest would be ignored.
  auto r = runCase("two_documents", validCase() + "---\nfoo: 1\n");
  expectError(r, {"two_documents.yaml:", "a second YAML document", "one case per file"});
}

TEST(CaseErrors, OverrideIndexThatIsNotANumber) {
  auto r = runCase("override_name_index", validCase(), "--set bodies[x].spacing=1");
  expectError(r, {"--set bodies[x].spacing=1", "'bodies' is a list, found 'x'",
                  "an index from 0 to 0"});
}

// ---- the audit's leftovers (session 22) --------------------------------------------------------

TEST(CaseErrors, TabInTheIndentationIsNamed) {
  // yaml-cpp reports a tab as some other error at a later position.
  std::string c = validCase();
  c.replace(c.find("    spacing"), 4, "\t");
  expectError(runCase("tab_indent", c),
              {"tab_indent.yaml:", "YAML syntax error", "found a tab in the indentation at ",
               "tab_indent.yaml:8:1,", "expected spaces"});
}

TEST(CaseErrors, UnclosedBracketIsNamedWhereItOpens) {
  // yaml-cpp reports it where it gave up, the next section's line. A '}' in a quoted string or
  // a comment does not close it.
  expectError(runCase("unclosed_brace", "materials:\n  - {name: \"st}eel\", density: 7800 # }\n"
                                        "bodies: []\n"),
              {"unclosed_brace.yaml:3:", "end of map flow not found", "the bracket opened at ",
               "unclosed_brace.yaml:2:5 is not closed"});
}

TEST(CaseErrors, UnknownUnitIsCalledUnknownAndTheQuantitysUnitsAreListed) {
  expectError(runCase("unknown_unit", validCase("{value: 7.8, unit: lb/ft^3}")),
              {"unknown_unit.yaml:3:", "materials[0].density",
               "unit 'lb/ft^3', which tlsph does not know", "expected 'kg/m^3', 'g/cm^3'"});
  std::string c = validCase();
  c.replace(c.find("spacing: 0.5e-3"), 15, "spacing: {value: 0.5, unit: MPa}");
  expectError(runCase("wrong_quantity_unit", c),
              {"wrong_quantity_unit.yaml:8:", "bodies[0].spacing",
               "unit 'MPa', which is not a unit of 'm' (it converts to 'Pa')",
               "expected 'm', 'cm', 'mm', 'um'"});
}

TEST(CaseErrors, BoxCornersInTheWrongOrderAreQuoted) {
  std::string c = validCase();
  c.replace(c.find("max: [2.0e-3, 2.0e-3"), 20, "max: [2.0e-3, -1.0e-3");
  expectError(runCase("box_corners", c),
              {"box_corners.yaml:7:", "bodies[0].geometry.max",
               "found max[1] = -0.001 m below min[1] = 0 m", "max >= min in every direction"});
}

TEST(CaseErrors, ParticleFileErrorNamesTheCaseKeyThatReadIt) {
  // With several bodies read from files, the file's own line alone does not say which body.
  std::ofstream(scratch() / "bad_column.csv") << "x,y,z\n0,0,0\n0.001,0,zero\n";
  std::string c = validCase();
  c.replace(c.find("{type: box, min: [0, 0, 0], max: [2.0e-3, 2.0e-3, 2.0e-3]}"), 58,
            "{type: file, path: bad_column.csv}");
  expectError(runCase("bad_column", c),
              {"bad_column.yaml:7:", "bodies[0].geometry.path: ", "bad_column.csv:3: column z",
               "found 'zero'", "expected a finite number"});
}

TEST(CaseErrors, BodyThatStartsAboveItsMeltTemperature) {
  // Johnson-Cook's flow stress is zero from the melt temperature up: the body would start
  // liquid (a temperature written in degrees Celsius as if it were kelvin, for example).
  std::string c = mechanicsCase("    initial_temperature: 1900.0\n");
  c.replace(c.find("poisson_ratio: 0.3}"), 19,
            "poisson_ratio: 0.3}\n    flow_stress: {type: johnson-cook, A: 175.0e+6, B: 380.0e+6, "
            "n: 0.32, melt_temperature: 1811.0}");
  expectError(runCase("above_melt", c),
              {"above_melt.yaml:5:", "materials[0].flow_stress.melt_temperature",
               "found 1811 K, not above the initial_temperature 1900 K of body 'block'",
               "a body that starts solid"});
}

TEST(CaseErrors, UnknownButcherTableIsAnInputErrorListingTheTables) {
  // ARKODE printed its own error line for an unknown name before tlsph's message.
  const CliResult r =
      runCase("erk_table", thermalCase("    integrator: {type: arkode-erk, table: ARKODE_RK4}\n"));
  expectError(r, {"erk_table.yaml:12:", "modules.thermal.integrator.table", "found 'ARKODE_RK4'",
                  "ARKODE_BOGACKI_SHAMPINE_4_2_3", "ARKODE_DORMAND_PRINCE_7_4_5"});
  EXPECT_EQ(r.err.find("[ARKODE"), std::string::npos) << r.err;
  // A table without an embedded error estimate failed at the first step, after set-up and the
  // first frame (exit 4, "ARK_ILL_INPUT"): the adaptive integrator cannot use it.
  expectError(runCase("erk_no_embedding", thermalCase("    integrator: {type: arkode-erk, "
                                                      "table: ARKODE_KNOTH_WOLKE_3_3}\n")),
              {"erk_no_embedding.yaml:12:", "found 'ARKODE_KNOTH_WOLKE_3_3'", "expected one of"});
  // Nor one that ERKStep 6.4 mistakes for first-same-as-last (SUNDIALS issue #311).
  const CliResult heun = runCase("erk_heun", thermalCase("    integrator: {type: arkode-erk, "
                                                        "table: ARKODE_HEUN_EULER_2_1_2}\n"));
  expectError(heun, {"erk_heun.yaml:12:", "found 'ARKODE_HEUN_EULER_2_1_2'",
                     "expected one of ARKODE_BOGACKI_SHAMPINE_4_2_3, ARKODE_ZONNEVELD_5_3_4, "
                     "ARKODE_CASH_KARP_6_4_5, ARKODE_FEHLBERG_6_4_5, "
                     "ARKODE_DORMAND_PRINCE_7_4_5"});
}

TEST(CaseErrors, CaseFilePathThatIsNotUtf8) {
  // The case name goes into summary.json, whose writer refuses it only after the whole run.
  expectError(runCase("rod_\xff", validCase()), {"rod_", "not UTF-8"});
}

TEST(CaseErrors, RestartOntoAChangedBodyIsRefused) {
  // The checkpoint's masses were those of density 7800: restored onto a case of density 7000
  // they would disagree with the material the modules read.
  const CliResult r = runThenRestart("changed", mechanicsCase(),
                                     "--set materials[0].density=7000 --set time.end=2.0e-6");
  expectError(r, {"checkpoint.h5", "field 'mass' of body 'block' differs from the case's at "
                  "particle 0", "in the file", "density must not change"});
}

// ---- from the second audit (session 22) -------------------------------------------------------

// `c` with the lines `text` inserted before the first line that starts with `key`.
std::string insertBefore(std::string c, const std::string& key, const std::string& text) {
  return c.insert(c.find("\n" + key) + 1, text);
}

TEST(CaseErrors, EmptyValueOfAKeyWithADefaultIsRefused) {
  // It silently meant the default: `--set modules.mechanics.cfl=` ran at cfl 0.3.
  expectError(runCase("empty_default", mechanicsCase(), "--set modules.mechanics.cfl="),
              {"modules.mechanics.cfl", "found an empty value", "expected a number > 0"});
  expectError(runCase("empty_list", mechanicsCase(), "--set tools="),
              {"tools", "found an empty value", "[] for none"});
}

TEST(CaseErrors, OptionWhereAPathBelongs) {
  // `-o --overwrite` wrote a folder named "--overwrite"; `--restart ""` ran afresh.
  const fs::path dir = scratch();
  std::ofstream(dir / "flags.yaml") << mechanicsCase();
  const std::string run = "cd " + dir.string() + " && " + TLSPH_BINARY + " run flags.yaml ";
  EXPECT_EQ(WEXITSTATUS(std::system((run + "-o --overwrite -q 2> /dev/null").c_str())), 2);
  EXPECT_FALSE(fs::exists(dir / "--overwrite"));
  EXPECT_EQ(WEXITSTATUS(std::system((run + "--restart '' -q 2> /dev/null").c_str())), 2);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(CaseErrors, ToolNameThatMakesAnotherHistoryColumn) {
  // A tool named "tool" wrote its work over the mechanics module's total tool_work.
  const std::string c = insertBefore(
      mechanicsCase(), "modules:",
      "tools: [{type: plane, name: tool, point: [0, 0, -1.0e-3], normal: [0, 0, 1]}]\n");
  expectError(runCase("tool_column", c),
              {"tool_column.yaml", "history column 'tool_work' is written twice", "rename one"});
}

TEST(CaseErrors, ConductionSlabMetricIsCheckedAtSetUp) {
  // Both were found only at the end of the run (exit 3), or never (an error of range 'null').
  const std::string c = insertBefore(mechanicsCase(), "time:",
                                     "metrics: [{type: conduction-slab, body: block, thickness: "
                                     "2.0e-3, face_temperature: 300.0, initial_temperature: "
                                     "293.0}]\n");
  expectError(runCase("slab_without_temperature", c),
              {"slab_without_temperature.yaml:", "metrics[0].body",
               "'block', which has no temperature field", "a body the thermal module acts on"});
  const std::string t = insertBefore(thermalCase("    {}\n"), "time:",
                                     "metrics: [{type: conduction-slab, body: slab, thickness: "
                                     "2.0e-3, face_temperature: 293.0, initial_temperature: "
                                     "293.0}]\n");
  expectError(runCase("slab_without_range", t),
              {"slab_without_range.yaml:", "metrics[0].face_temperature",
               "found the initial_temperature (293", "a face temperature different from it"});
  // The slab's centres lie at 0.25 to 1.75 mm: a thickness of 2 mm would compare the series
  // with particles that are not on its faces.
  const std::string d = insertBefore(thermalCase("    {}\n"), "time:",
                                     "metrics: [{type: conduction-slab, body: slab, thickness: "
                                     "2.0e-3, face_temperature: 300.0, initial_temperature: "
                                     "293.0}]\n");
  expectError(runCase("slab_dimensions", d),
              {"slab_dimensions.yaml:", "metrics[0].thickness", "found 0.002 m, but the particle "
               "layers of body 'slab' along axis (1 0 0) span 0.0015 m", "within half a spacing"});
}

TEST(CaseErrors, TimeStepCollapseIsRelativeToTheRunAndNamesTheParticle) {
  // A run bounded by time.max_steps far from time.end is not a collapse (it was: the floor was
  // 1e-12 of time.end); it ends with stopped_by time.max_steps.
  const CliResult bounded =
      runCase("bounded", mechanicsCase(), "--set time.end=1.0e+5 --set time.max_steps=10");
  EXPECT_EQ(bounded.exitCode, 0) << bounded.err;
  std::stringstream summary;
  summary << std::ifstream(scratch() / "bounded_out" / "summary.json").rdbuf();
  EXPECT_NE(summary.str().find("\"stopped_by\": \"time.max_steps\""), std::string::npos);
  // A first step that would need over 1e12 steps to time.end (sound speed 5e15 m/s) is the
  // input's doing: refused at set-up, naming the particle and the quantities that set the step
  // (it ran, created the output folder and was called a collapse, exit 4).
  expectError(runCase("collapsed", mechanicsCase(), "--set materials[0].density=1e-20"),
              {"collapsed.yaml:", "time.end: found 1e-06 s, about", "steps of the first step",
               "set by body 'block' particle", "sound speed 5.", "smallest stretch 1",
               "a time.end within 1e12 steps", "or time.max_steps to bound the run"});
  // And so is a time.end a million seconds away from a 1e-7 s step, which passed `check`.
  expectError(runCase("far_end", mechanicsCase(), "--set time.end=1.0e+6"),
              {"far_end.yaml:", "time.end: found 1e+06 s"});
}

// The plan prints the numbers as given: a fixed one-digit precision leaked from the neighbour
// count into every later number (time.end 7.5e-5 printed as 7e-05) and the step count
// overflowed for a far time.end bounded by time.max_steps.
TEST(CaseErrors, CheckPrintsThePlansNumbersAsGiven) {
  const fs::path dir = scratch();
  std::ofstream(dir / "plan.yaml") << mechanicsCase();
  const fs::path out = dir / "plan.txt";
  const std::string cmd = std::string(TLSPH_BINARY) + " check " + (dir / "plan.yaml").string() +
                          " --set time.end=7.5e-5 --set time.start=1.25e-5 > " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::stringstream plan;
  plan << std::ifstream(out).rdbuf();
  EXPECT_NE(plan.str().find("time: 1.25e-05 s to 7.5e-05 s"), std::string::npos) << plan.str();
  const std::string bounded = std::string(TLSPH_BINARY) + " check " +
                              (dir / "plan.yaml").string() +
                              " --set time.end=1e300 --set time.max_steps=50 > " + out.string();
  ASSERT_EQ(std::system(bounded.c_str()), 0);
  std::stringstream capped;
  capped << std::ifstream(out).rdbuf();
  EXPECT_NE(capped.str().find("at most 50 steps (time.max_steps)"), std::string::npos)
      << capped.str();
  EXPECT_NE(capped.str().find("about 50 steps"), std::string::npos) << capped.str();
  // What the outputs will hold (the start and end always): frames every 100 steps and history
  // rows every 10 by default; a frame interval shorter than the step is pointed out.
  EXPECT_NE(capped.str().find("output: about 2 frames of 1 body, about 7 history rows, a "
                              "checkpoint at the end"),
            std::string::npos)
      << capped.str();
  const std::string everyStep = std::string(TLSPH_BINARY) + " check " +
                                (dir / "plan.yaml").string() +
                                " --set time.end=1e-3 --set time.max_steps=500"
                                " --set output.frames_every_seconds=1e-12"
                                " --set output.checkpoint=false > " + out.string();
  ASSERT_EQ(std::system(everyStep.c_str()), 0);
  std::stringstream dense;
  dense << std::ifstream(out).rdbuf();
  for (const char* part : {"frames of 1 body (about one every step: check frames_every_steps",
                           "no checkpoint"})
    EXPECT_NE(dense.str().find(part), std::string::npos) << part << " in " << dense.str();
}

// A write that fails (here a file-size limit, EFBIG; a full disk gives ENOSPC the same way) ends
// the run with exit 6 and a message naming the file and the reason, leaves no temporary and no
// partial file, and says so in summary.json. A failed checkpoint used to end in a segfault
// (exit 139: HDF5's exit handler closing the failed file), a failed frame in exit 10 after a
// screen of VTK dumps.
TEST(CaseErrors, OutputThatCannotBeWrittenStopsTheRunWithItsReason) {
  const fs::path dir = scratch();
  std::ofstream(dir / "limited.yaml") << mechanicsCase();
  for (const std::string& which : {std::string("checkpoint"), std::string("frame")}) {
    const fs::path out = dir / ("limited_" + which), err = dir / ("limited_" + which + ".err");
    fs::remove_all(out);
    const std::string only = which == "checkpoint" ? "--set output.frames=false"
                                                   : "--set output.checkpoint=false";
    const std::string cmd = "bash -c \"trap '' XFSZ; ulimit -f 4; " + std::string(TLSPH_BINARY) +
                            " run " + (dir / "limited.yaml").string() + " -o " + out.string() +
                            " -q " + only + " 2> " + err.string() + " > /dev/null\"";
    EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 6) << which;
    std::stringstream message, summary;
    message << std::ifstream(err).rdbuf();
    const std::string what = which == "checkpoint" ? "cannot write checkpoint '"
                                                   : "cannot write VTU frame '";
    EXPECT_NE(message.str().find(what + out.string()), std::string::npos) << message.str();
    EXPECT_NE(message.str().find("File too large"), std::string::npos) << message.str();
    EXPECT_EQ(message.str().find("vtkExecutive"), std::string::npos) << message.str();
    for (const auto& entry : fs::recursive_directory_iterator(out))
      EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
    EXPECT_FALSE(fs::exists(out / "checkpoint.h5"));
    summary << std::ifstream(out / "summary.json").rdbuf();
    EXPECT_NE(summary.str().find("\"status\": \"output_failed\""), std::string::npos)
        << summary.str();
  }
}

TEST(CaseErrors, InterruptWithoutCheckpointsSaysSo) {
  // "checkpoint and summary written" was printed with output.checkpoint false.
  const fs::path dir = scratch();
  std::ofstream(dir / "endless.yaml") << mechanicsCase();
  const fs::path out = dir / "endless_out", err = dir / "endless.err";
  fs::remove_all(out);
  const std::string cmd = std::string(TLSPH_BINARY) + " run " + (dir / "endless.yaml").string() +
                          " -o " + out.string() +
                          " --set time.end=1.0 --set output.checkpoint=false -q 2> " +
                          err.string() + " > /dev/null & pid=$!; sleep 1; kill -INT $pid; "
                          "wait $pid; exit $?";
  EXPECT_EQ(WEXITSTATUS(std::system(("bash -c '" + cmd + "'").c_str())), 5);
  std::stringstream ss;
  ss << std::ifstream(err).rdbuf();
  EXPECT_NE(ss.str().find("summary written (no checkpoint: output.checkpoint is false"),
            std::string::npos) << ss.str();
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
}

TEST(CaseErrors, RestartRemovesTheTemporariesOfAKilledProcess) {
  // A process killed while writing leaves <file>.tmp-<pid> (5 MB for a checkpoint), which a
  // restart left in place.
  const fs::path out = scratch() / "leftover_out";
  const CliResult r =
      runThenRestart("leftover", mechanicsCase(), "--set time.end=2.0e-6", [](const fs::path& o) {
        std::ofstream(o / "checkpoint.h5.tmp-4242") << "partial";
        std::ofstream(o / "frames" / "block_0001.vtu.tmp-4242") << "partial";
        std::ofstream(o / "notes.tmp-x") << "not a temporary of tlsph";
        return o / "checkpoint.h5";
      });
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5.tmp-4242"));
  EXPECT_FALSE(fs::exists(out / "frames" / "block_0001.vtu.tmp-4242"));
  EXPECT_TRUE(fs::exists(out / "notes.tmp-x"));
}

TEST(CaseErrors, BodyThatTheContactDoesNotStopIsAnInstability) {
  // At 100 km/s the particles passed 7 mm through the wall and the run ended "completed".
  const std::string c = insertBefore(
      mechanicsCase(), "modules:",
      "tools: [{type: plane, name: wall, point: [0, 0, -0.25e-3], normal: [0, 0, 1]}]\n");
  const CliResult r = runCase("through_wall", c,
                              "--set 'bodies[0].initial_velocity=[0, 0, -1.0e+5]' "
                              "--set time.end=1.0e-7");
  EXPECT_EQ(r.exitCode, 4) << r.err;
  for (const char* part : {"body 'block', particle", "quantity penetration", "inside tool 'wall'",
                           "raise contact_penalty"})
    EXPECT_NE(r.err.find(part), std::string::npos) << part << " in " << r.err;
}

TEST(CaseErrors, EnergyGuardWarmsUpFromTheFirstInputNotFromStepZero) {
  // A bar (its base 3.45 mm up) reaches the block at rest near step 80: at the contact step
  // the balance error is 5 % of a still tiny input, and falls as the input grows. The guard's 50-step warm-up counted
  // from step 0 and stopped this healthy run (exit 4, 0.0535 > 0.05); its end must close the
  // balance (conservation of energy) to well under the bound.
  const std::string c = insertBefore(
      mechanicsCase(), "modules:",
      "tools:\n"
      "  - {type: cylinder, name: bar, base: [-1.0e-3, 1.0e-3, 3.45e-3], axis: [1, 0, 0],\n"
      "     radius: 1.0e-3, length: 4.0e-3, velocity: [0, 0, -100.0]}\n"
      "  - {type: plane, name: wall, point: [0, 0, -0.25e-3], normal: [0, 0, 1]}\n");
  const CliResult r =
      runCase("bar_reaches_block", c, "--set time.end=5.0e-6 --set modules.mechanics.cfl=0.4");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream history(scratch() / "bar_reaches_block_out" / "history.csv");
  std::string header, line, last;
  std::getline(history, header);
  while (std::getline(history, line)) last = line;
  std::size_t column = 0;
  for (std::size_t at = 0; at < header.find("energy_balance_error"); ++at)
    column += header[at] == ',';
  std::stringstream cells(last);
  std::string cell;
  for (std::size_t k = 0; k <= column; ++k) std::getline(cells, cell, ',');
  EXPECT_LT(std::stod(cell), 0.01) << header << "\n" << last;
}

TEST(CaseErrors, OverridePathsAreWellFormedAndSetOnce) {
  // 'time..end' read as time.end; a second --set of a key silently won.
  expectError(runCase("override_form", validCase(), "--set time..end=2.0e-6"),
              {"--set time..end=2.0e-6", "found the key path 'time..end'", "joined by '.'"});
  expectError(runCase("override_twice", validCase(),
                      "--set time.end=2.0e-6 --set time.end=3.0e-6"),
              {"--set time.end=3.0e-6", "'time.end' set by an earlier --set too",
               "each key once"});
}

// An initial length (or axis) that does not fit the body gave a wrong error only after the run.
TEST(CaseErrors, TaylorMetricLengthMustBeTheBodysAlongItsAxis) {
  const std::string metric =
      "  - {type: taylor-impact, body: block, axis: [1, 0, 0], initial_length: 5.0e-3}\n";
  expectError(runCase("taylor_length",
                      insertBefore(mechanicsCase(), "time:", "metrics:\n" + metric)),
              {"taylor_length.yaml:", "metrics[0].initial_length", "found 0.005 m",
               "body 'block' is 0.002 m long along axis (1 0 0)",
               "the rod's length along axis, within one spacing"});
}

TEST(CaseErrors, MetricTypeListedTwice) {
  // The second taylor-impact metric replaced the first in summary.json.
  const std::string metric =
      "  - {type: taylor-impact, body: block, axis: [0, 0, 1], initial_length: 2.0e-3}\n";
  expectError(runCase("metric_twice",
                      insertBefore(mechanicsCase(), "time:", "metrics:\n" + metric + metric)),
              {"metric_twice.yaml:", "metrics[1].type", "'taylor-impact' a second time",
               "each metric type once"});
}

TEST(CaseErrors, RelativeToleranceAboveOne) {
  expectError(runCase("rtol", thermalCase("    integrator: {type: arkode-dirk, rtol: 10}\n")),
              {"rtol.yaml:12:", "modules.thermal.integrator.rtol", "found 10", "<= 1"});
}

TEST(CaseErrors, TruncatedCheckpointIsCalledTruncated) {
  const CliResult r =
      runThenRestart("truncated", mechanicsCase(), "--set time.end=2.0e-6", [](const fs::path& o) {
        const fs::path cut = o / "cut.h5";
        EXPECT_EQ(std::system(("head -c 1000 " + (o / "checkpoint.h5").string() + " > " +
                               cut.string()).c_str()),
                  0);
        return cut;
      });
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("cut.h5': cannot open it: an HDF5 file that is truncated or damaged"),
            std::string::npos) << r.err;
}

// The tlsph command line: run, check, help, study. This is tlsph-main, which the `tlsph`
// launcher (app/launcher.c) executes with the huge-page tunable set.
//   tlsph run CASE [-o OUT] [--set key.path=value]... [--overwrite]
//   tlsph run CASE --restart OUT/checkpoint.h5    continue a run in OUT/ from its checkpoint
//   tlsph check CASE [--set ...]      validate and print the plan; runs nothing
//   tlsph help [NAME]                 the case-file reference, from the objects' own schemas
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>

#include "framework/errors.hpp"
#include "framework/huge_pages.hpp"
#include "framework/registry.hpp"
#include "framework/section_timer.hpp"
#include "framework/simulation.hpp"
#include "framework/study.hpp"

namespace {

using namespace tlsph;

int printHelp(const std::string& name) {
  const auto& entries = HelpIndex::instance().entries();
  if (name.empty()) {
    std::cout << "tlsph case-file reference. `tlsph help NAME` describes one entry.\n";
    std::map<std::string, std::vector<std::string>> byCategory;
    for (const auto& e : entries) byCategory[e.category].push_back(e.name);
    for (const auto& [cat, names] : byCategory) {
      std::cout << "\n" << cat << ":\n ";
      for (const auto& n : names) std::cout << " " << n;
      std::cout << "\n";
    }
    return kExitOk;
  }
  int found = 0;
  // An entry of that name is described with its keys; "case" and "study" are also categories,
  // and the messages that say "see tlsph help case" mean the entry.
  for (const auto& e : entries) {
    const Schema s = e.schema();
    if (e.name != name && s.name() != name) continue;
    std::cout << (found++ ? "\n" : "") << "[" << e.category << "] " << s.describe();
  }
  if (found) return kExitOk;
  // A category name lists its entries with their one-line documentation.
  for (const auto& e : entries)
    if (e.category == name) {
      if (!found++) std::cout << name << ":\n";
      std::cout << "  " << e.name << ": " << e.schema().doc() << "\n";
    }
  if (!found) {
    std::cerr << "tlsph help: no entry named '" << name << "' (run `tlsph help` for the list)\n";
    return kExitInput;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  // First: started directly (not by the launcher), it may replace this process.
  reexecWithHugePageMalloc(argv);
  CLI::App app{"tlsph: coupled thermomechanical total-Lagrangian SPH for solids"};
  app.set_version_flag("--version", std::string("tlsph ") + TLSPH_VERSION);
  app.require_subcommand(1);

  std::string caseFile, outDir = "out", helpName, restartFrom;
  std::vector<std::string> overrides;
  bool overwrite = false, quiet = false;

  // A value that is empty or looks like an option is a forgotten value: `-o --overwrite` wrote
  // a folder named "--overwrite", `--restart ""` ran afresh.
  const CLI::Validator aValue(
      [](std::string& v) -> std::string {
        if (v.empty()) return "found an empty value, expected a path";
        if (v[0] == '-') return "found the option '" + v + "', expected a path before it";
        return "";
      },
      "PATH");
  auto* run = app.add_subcommand("run", "run a case");
  run->add_option("case", caseFile, "case file (YAML)")->required();
  run->add_option("-o,--output", outDir, "output folder")->capture_default_str()->check(aValue);
  run->add_option("--set", overrides, "override a case-file key: key.path=value (repeatable)");
  run->add_flag("--overwrite", overwrite, "replace an existing output folder");
  run->add_flag("-q,--quiet", quiet, "no progress lines");
  auto* restartOpt = run->add_option(
      "--restart", restartFrom,
      "continue the run from this checkpoint (OUT/checkpoint.h5 of an earlier run of the same "
      "case), in its folder OUT: history.csv, frames and summary.json are continued")
      ->check(aValue);
  restartOpt->excludes("--overwrite");

  auto* check = app.add_subcommand("check", "validate a case and print its plan; runs nothing");
  check->add_option("case", caseFile, "case file (YAML)")->required();
  check->add_option("--set", overrides, "override a case-file key: key.path=value (repeatable)");

  std::string studyFile, onlyFamily;
  auto* study = app.add_subcommand("study", "run a case over families of settings: error against run time");
  study->add_option("study", studyFile, "study file (YAML)")->required();
  study->add_option("--family", onlyFamily, "run only this family");

  auto* help = app.add_subcommand("help", "case-file reference");
  help->add_option("name", helpName, "entry to describe (a module, material model, ...)");

  // CLI11 reads an unknown first word as a stray argument and says "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "error: unknown command '" << argv[1] << "': expected one of " << names
                << " (see tlsph --help)\n";
      return kExitInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitInput;
  }

  try {
    if (*help) return printHelp(helpName);
    if (*study) {
      // Not streamed beside the call: a study that fails would print the prefix alone.
      const std::string written = runStudy(studyFile, onlyFamily);
      std::cout << "study written: " << written << "\n";
      return kExitOk;
    }
    const Input root = Input::loadFile(caseFile, overrides);
    Simulation sim(root);
    if (*check) {
      sim.printPlan(std::cout);
      return kExitOk;
    }
    RunOptions options;
    if (!restartFrom.empty()) {
      namespace fs = std::filesystem;
      const fs::path folder = fs::absolute(restartFrom).parent_path();
      if (run->count("--output") && fs::weakly_canonical(outDir) != fs::weakly_canonical(folder))
        throw InputError("--restart continues the run in the checkpoint's folder '" +
                         folder.string() + "'; -o " + outDir + " names another one (drop -o)");
      outDir = folder.string();
      options.restartFrom = restartFrom;
    }
    options.outDir = outDir;
    options.overwrite = overwrite;
    options.caseFile = caseFile;
    options.showProgress = !quiet;
    const auto summary = sim.run(options);
    if (!quiet) std::cout << SectionTimer::table(summary["timing"]);
    std::cout << "completed: " << summary["steps"] << " steps, " << summary["particles"]
              << " particles, wall time " << summary["wall_time_s"].get<double>() << " s; outputs in "
              << outDir << "/\n";
    if (summary["stopped_by"] == "time.max_steps")
      std::cout << "note: stopped by time.max_steps at t = " << summary["simulated_time_s"]
                << " s, before time.end; the metrics are of that state\n";
    return kExitOk;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitInput;
  } catch (const SetupError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitSetup;
  } catch (const InstabilityError& e) {
    std::cerr << "unstable: " << e.what() << "\n";
    return kExitUnstable;
  } catch (const InterruptedError& e) {
    std::cerr << "interrupted: " << e.what() << "\n";
    return kExitInterrupted;
  } catch (const OutputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    // Not through exit(): HDF5 1.10's exit handler closes the checkpoint whose write failed
    // and crashes in H5F__close_cb (measured: a full disk, exit 139 after the message).
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    std::_Exit(kExitOutput);
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

#include "framework/study.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "framework/output/atomic_file.hpp"
#include "framework/output/number_format.hpp"
#include "framework/output/output_folder.hpp"
#include "framework/registry.hpp"
#include "framework/simulation.hpp"

namespace tlsph {

Schema studySchema() {
  Schema s("study",
           "A study: one case run over families of settings, recording wall time and metrics "
           "in study.csv, a row per setting with its status (completed, or unstable: "
           "<diagnosis>). An unstable setting does not stop the study: its row keeps the "
           "particles, steps and wall time of its summary, its metrics stay empty, the later "
           "settings run, and the study then exits with code 4.");
  s.string("case", "case file, relative to the study file");
  s.string("output",
           "folder for study.csv, study.png and the runs, relative to the study file; not the "
           "study's or the case's own folder");
  s.string("error_metric", "the metric plotted against wall time (a key of summary metrics)");
  s.string("error_label", "axis label of the error").defaultValue("\"error\"");
  s.string("metrics", "further metrics to record, comma separated").defaultValue("\"\"");
  s.boolean("keep_frames", "keep the runs' frames (large)").defaultValue("false");
  s.sectionList("families", "families of settings, each a line in the plot")
      .documentedBy("study-family");
  s.sectionList("reference_points", "published points {label, wall_time_s, error}")
      .defaultValue("[]").documentedBy("study-point");
  return s;
}

namespace {

Schema familySchema() {
  Schema s("study-family", "A family of settings: one line of the error-against-time plot.");
  s.string("name", "name of the family");
  s.sectionList("settings", "settings, each {label, set: \"key=value key=value ...\"}")
      .documentedBy("study-setting");
  return s;
}
Schema settingSchema() {
  Schema s("study-setting", "One run of a study.");
  s.string("label", "label of the setting");
  s.string("set", "overrides key=value, separated by spaces").defaultValue("\"\"");
  return s;
}
Schema pointSchema() {
  Schema s("study-point", "A published result to show beside the study's lines.");
  s.string("label", "where it comes from");
  s.real("wall_time_s", "s", "its run time").positive();
  s.real("error", "1", "its error, in the unit of error_metric").nonNegative();
  return s;
}
[[maybe_unused]] const bool registeredHelp = [] {
  auto& h = HelpIndex::instance();
  h.add({"study", "study", &studySchema});
  h.add({"study", "study-family", &familySchema});
  h.add({"study", "study-setting", &settingSchema});
  h.add({"study", "study-point", &pointSchema});
  return true;
}();

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// summary.metrics["a"]["b"] as "a.b", numbers only.
const nlohmann::json* metricAt(const nlohmann::json& metrics, const std::string& key) {
  const nlohmann::json* j = &metrics;
  for (const auto& part : split(key, '.')) {
    if (!j->is_object() || !j->contains(part)) return nullptr;
    j = &(*j)[part];
  }
  return j->is_number() ? j : nullptr;
}

// A metric key is looked up in summary.metrics first, then in the whole summary
// (e.g. mechanics.energy_balance_error).
const nlohmann::json* findMetric(const nlohmann::json& summary, const std::string& key) {
  const nlohmann::json* v = summary.contains("metrics") ? metricAt(summary["metrics"], key)
                                                         : nullptr;
  return v ? v : metricAt(summary, key);
}

// The names findMetric accepts, for the message of a name it did not find.
void numericKeys(const nlohmann::json& j, const std::string& prefix, std::string& out) {
  for (const auto& [key, value] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) numericKeys(value, name, out);
    if (value.is_number()) out += (out.empty() ? "" : ", ") + name;
  }
}

// RFC 4180: a cell with a separator, quote or line break is quoted, its quotes doubled.
std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// An argv, not a shell command: labels and paths come from the study file.
void runPlot(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  int status = 0;
  bool ok = posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) == 0;
  if (ok) {
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  if (ok) return;
  std::string command;
  for (const auto& a : args) command += (command.empty() ? "" : " ") + a;
  std::cerr << "study: the plot failed (is python3-matplotlib installed?): " << command << "\n";
}

}  // namespace

std::string runStudy(const std::string& studyFile, const std::string& only) {
  namespace fs = std::filesystem;
  // Input::loadFile would call it a case file.
  if (!fs::exists(studyFile)) throw InputError(studyFile + ": cannot open the study file");
  const Input study = Input::loadFile(studyFile).validated(studySchema());
  const fs::path base = fs::path(studyFile).parent_path();
  const fs::path casePath = base / study.string("case");
  const fs::path outDir = base / study.string("output");
  // study.csv would replace a file of the study's, and runs/ would mix with its files.
  if (study.string("output").empty())
    study.fail("output", "an empty value", "a folder of its own for the study's outputs");
  auto refuseFolderOf = [&](const std::string& owner, const fs::path& dir) {
    std::error_code ec;  // a folder that does not exist yet is nobody's
    if (fs::equivalent(outDir, dir.empty() ? "." : dir, ec))
      study.fail("output", "'" + study.string("output") + "', the " + owner + "'s own folder",
                 "a folder of its own for the study's outputs");
  };
  refuseFolderOf("study file", base);
  refuseFolderOf("case file", casePath.parent_path());
  std::vector<std::string> metrics{study.string("error_metric")};
  for (auto m : split(study.string("metrics"), ',')) {
    m.erase(0, m.find_first_not_of(" \t"));
    m.erase(m.find_last_not_of(" \t") + 1);
    if (!m.empty()) metrics.push_back(m);
  }

  // Validate every family, setting and point before running any (a typo must not cost hours).
  struct Setting {
    std::string family, label;
    std::vector<std::string> overrides;
  };
  std::vector<Setting> settings;
  std::map<std::string, std::string> runFolderOwners;  // runs/ folder name -> setting's position
  // The case on its own first, so that its own errors are not put down to a setting's `set`.
  Simulation plain(Input::loadFile(casePath.string()));
  for (const auto& rawFamily : study.sectionList("families")) {
    const Input f = rawFamily.validated(familySchema());
    if (!only.empty() && f.string("name") != only) continue;
    if (f.sectionList("settings").empty())
      f.fail("settings", "an empty list", "at least one setting {label, set}");
    for (const auto& rawSetting : f.sectionList("settings")) {
      const Input s = rawSetting.validated(settingSchema());
      Setting st{f.string("name"), s.string("label"), split(s.string("set"), ' ')};
      // "<family>_<label>" names the run's folder under runs/: it must stay there.
      auto inRunsFolder = [](const Input& in, const char* key, const std::string& text) {
        if (text.empty()) in.fail(key, "an empty value", "a name (it names a run folder)");
        if (text.find_first_of("/\\") != std::string::npos || text == "." || text == "..")
          in.fail(key, "'" + text + "'", "text without '/' or '\\' (it names a run folder)");
      };
      inRunsFolder(f, "name", st.family);
      inRunsFolder(s, "label", st.label);
      const std::string runFolder = st.family + "_" + st.label;
      const std::string here = "family '" + st.family + "', setting '" + st.label + "' (" +
                               s.where("label") + ")";
      if (const auto [it, isNew] = runFolderOwners.emplace(runFolder, here); !isNew)
        s.fail("label", "'" + st.label + "', whose run folder runs/" + runFolder +
                            " is also that of " + it->second,
               "a family and label that name a run folder of their own");
      try {
        Simulation check(Input::loadFile(casePath.string(), st.overrides));
      } catch (const InputError& e) {
        throw InputError(s.where("set") + ": " + s.keyPath("set") + ": " + e.what());
      }
      // A folder of runs/ that the run would refuse to replace stops the study now, not when
      // its turn comes after hours of the others.
      try {
        checkOutputFolder((outDir / "runs" / runFolder).string(), true, casePath.string());
      } catch (const InputError& e) {
        throw InputError(s.where("label") + ": " + s.keyPath("label") + ": " + e.what());
      }
      settings.push_back(std::move(st));
    }
  }
  if (settings.empty())
    study.fail("families", "no setting" + (only.empty() ? "" : " in family '" + only + "'"),
               "at least one setting");
  std::ostringstream points;  // the published points for the plot
  points << "label,wall_time_s,error\n";
  for (const auto& raw : study.sectionList("reference_points")) {
    const Input p = raw.validated(pointSchema());
    points << csvCell(p.string("label")) << "," << exactNumber(p.real("wall_time_s")) << ","
           << exactNumber(p.real("error")) << "\n";
  }

  fs::create_directories(outDir);
  std::ostringstream csv;
  csv << "family,setting,particles,steps,wall_time_s";
  for (const auto& m : metrics) csv << "," << csvCell(m);
  csv << ",status\n";
  std::string unstable;  // "family / label" of each unstable setting
  bool metricsChecked = false;
  for (const auto& st : settings) {
    std::cerr << "study: " << st.family << " / " << st.label << "\n";
    RunOptions opt;
    opt.outDir = (outDir / "runs" / (st.family + "_" + st.label)).string();
    opt.overwrite = true;
    opt.caseFile = casePath.string();
    opt.showProgress = false;
    nlohmann::json summary;
    std::string status = "completed";
    bool completed = true;
    try {
      Simulation sim(Input::loadFile(casePath.string(), st.overrides));
      summary = sim.run(opt);
    } catch (const InstabilityError& e) {
      std::cerr << "study: " << st.family << " / " << st.label << ": " << e.what() << "\n";
      completed = false;
      status = std::string("unstable: ") + e.what();
      unstable += (unstable.empty() ? "" : ", ") + st.family + " / " + st.label;
      // The run writes its summary before it throws; its metrics are not evaluated.
      std::ifstream in(fs::path(opt.outDir) / "summary.json");
      if (in) summary = nlohmann::json::parse(in, nullptr, false);
      if (summary.is_discarded()) summary = nlohmann::json();
    }
    if (!study.boolean("keep_frames")) fs::remove_all(fs::path(opt.outDir) / "frames");
    // Which names a summary has shows only after a run: the first completed one tells, so that
    // a typo costs one run, not the study.
    if (!metricsChecked && completed) {
      metricsChecked = true;
      for (size_t i = 0; i < metrics.size(); ++i) {
        if (findMetric(summary, metrics[i])) continue;
        std::string known;  // summary.metrics' names as a study writes them, then the rest's
        nlohmann::json rest = summary;
        rest.erase("metrics");
        numericKeys(summary["metrics"], "", known);
        numericKeys(rest, "", known);
        study.fail(i == 0 ? "error_metric" : "metrics",
                   "'" + metrics[i] + "', which the summary of the first completed run (" +
                       st.family + " / " + st.label + ") does not have",
                   "one of its numeric keys: " + known);
      }
    }
    auto cell = [&summary](const char* key) {
      return summary.contains(key) && summary[key].is_number()
                 ? (summary[key].is_number_integer() ? std::to_string(summary[key].get<long>())
                                                     : exactNumber(summary[key].get<double>()))
                 : std::string();
    };
    csv << csvCell(st.family) << "," << csvCell(st.label) << "," << cell("particles") << ","
        << cell("steps") << "," << cell("wall_time_s");
    for (const auto& m : metrics) {
      const nlohmann::json* v = completed ? findMetric(summary, m) : nullptr;
      csv << "," << (v ? exactNumber(v->get<double>()) : "");
    }
    csv << "," << csvCell(status) << "\n";
    writeTextAtomically((outDir / "study.csv").string(), csv.str());  // partial studies survive
  }
  writeTextAtomically((outDir / "reference_points.csv").string(), points.str());
  // Debian's interpreter, which has python3-matplotlib (a pyenv python on PATH may not).
  runPlot({"/usr/bin/python3", std::string(TLSPH_SOURCE_DIR) + "/tools/plot_study.py",
           (outDir / "study.csv").string(), (outDir / "reference_points.csv").string(),
           (outDir / "study.png").string(), metrics[0], study.string("error_label")});
  if (!unstable.empty())
    throw InstabilityError("study written: " + (outDir / "study.csv").string() +
                           ", but these settings were unstable (their status in it): " + unstable);
  return (outDir / "study.csv").string();
}

}  // namespace tlsph

#include "framework/study.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "framework/output/atomic_file.hpp"
#include "framework/output/number_format.hpp"
#include "framework/registry.hpp"
#include "framework/simulation.hpp"

namespace tlsph {

Schema studySchema() {
  Schema s("study",
           "A study: one case run over families of settings, recording wall time and metrics.");
  s.string("case", "case file, relative to the study file");
  s.string("output", "folder for study.csv, study.png and the runs, relative to the study file");
  s.string("error_metric", "the metric plotted against wall time (a key of summary metrics)");
  s.string("error_label", "axis label of the error").defaultValue("\"error\"");
  s.string("metrics", "further metrics to record, comma separated").defaultValue("\"\"");
  s.boolean("keep_frames", "keep the runs' frames (large)").defaultValue("false");
  s.sectionList("families", "families of settings, each a line in the plot").documentedBy("study-family");
  s.sectionList("reference_points", "published points {label, wall_time_s, error}")
      .defaultValue("[]").documentedBy("study-point");
  return s;
}

namespace {

Schema familySchema() {
  Schema s("study-family", "A family of settings: one line of the error-against-time plot.");
  s.string("name", "name of the family");
  s.sectionList("settings", "settings, each {label, set: [key=value, ...]}")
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

std::string csvCell(const std::string& s) {
  return s.find_first_of(",\"") == std::string::npos ? s : "\"" + s + "\"";
}

}  // namespace

std::string runStudy(const std::string& studyFile, const std::string& only) {
  namespace fs = std::filesystem;
  const Input study = Input::loadFile(studyFile).validated(studySchema());
  const fs::path base = fs::path(studyFile).parent_path();
  const fs::path casePath = base / study.string("case");
  const fs::path outDir = base / study.string("output");
  std::vector<std::string> metrics{study.string("error_metric")};
  for (const auto& m : split(study.string("metrics"), ',')) metrics.push_back(m);

  // Validate every family and setting before running any (a typo must not cost hours).
  struct Setting {
    std::string family, label;
    std::vector<std::string> overrides;
  };
  std::vector<Setting> settings;
  for (const auto& rawFamily : study.sectionList("families")) {
    const Input f = rawFamily.validated(familySchema());
    if (!only.empty() && f.string("name") != only) continue;
    for (const auto& rawSetting : f.sectionList("settings")) {
      const Input s = rawSetting.validated(settingSchema());
      Setting st{f.string("name"), s.string("label"), split(s.string("set"), ' ')};
      // "<family>_<label>" names the run's folder under runs/: it must stay there.
      auto inRunsFolder = [](const Input& in, const char* key, const std::string& text) {
        if (text.find_first_of("/\\") != std::string::npos || text == "." || text == "..")
          in.fail(key, "'" + text + "'", "text without '/' or '\\' (it names a run folder)");
      };
      inRunsFolder(f, "name", st.family);
      inRunsFolder(s, "label", st.label);
      Simulation check(Input::loadFile(casePath.string(), st.overrides));
      settings.push_back(std::move(st));
    }
  }
  if (settings.empty()) study.fail("families", "no setting" + (only.empty() ? "" : " in family '" + only + "'"), "at least one setting");

  fs::create_directories(outDir);
  std::ostringstream csv;
  csv << "family,setting,particles,steps,wall_time_s";
  for (const auto& m : metrics) csv << "," << m;
  csv << "\n";
  for (const auto& st : settings) {
    std::cerr << "study: " << st.family << " / " << st.label << "\n";
    Simulation sim(Input::loadFile(casePath.string(), st.overrides));
    RunOptions opt;
    opt.outDir = (outDir / "runs" / (st.family + "_" + st.label)).string();
    opt.overwrite = true;
    opt.caseFile = casePath.string();
    opt.showProgress = false;
    const nlohmann::json summary = sim.run(opt);
    if (!study.boolean("keep_frames")) fs::remove_all(fs::path(opt.outDir) / "frames");
    csv << csvCell(st.family) << "," << csvCell(st.label) << "," << summary["particles"].get<long>()
        << "," << summary["steps"].get<long>() << ","
        << exactNumber(summary["wall_time_s"].get<double>());
    for (const auto& m : metrics) {
      // A metric key is looked up in summary.metrics first, then in the whole summary
      // (e.g. mechanics.energy_balance_error).
      const nlohmann::json* v = metricAt(summary["metrics"], m);
      if (!v) v = metricAt(summary, m);
      csv << "," << (v ? exactNumber(v->get<double>()) : "");
    }
    csv << "\n";
    writeTextAtomically((outDir / "study.csv").string(), csv.str());  // partial studies survive
  }
  // Published points for the plot.
  std::ostringstream points;
  points << "label,wall_time_s,error\n";
  for (const auto& raw : study.sectionList("reference_points")) {
    const Input p = raw.validated(pointSchema());
    points << csvCell(p.string("label")) << "," << exactNumber(p.real("wall_time_s")) << ","
           << exactNumber(p.real("error")) << "\n";
  }
  writeTextAtomically((outDir / "reference_points.csv").string(), points.str());
  // Debian's interpreter, which has python3-matplotlib (a pyenv python on PATH may not).
  const std::string plot = std::string("/usr/bin/python3 ") + TLSPH_SOURCE_DIR + "/tools/plot_study.py '" +
                           (outDir / "study.csv").string() + "' '" +
                           (outDir / "reference_points.csv").string() + "' '" +
                           (outDir / "study.png").string() + "' '" + study.string("error_metric") +
                           "' '" + study.string("error_label") + "'";
  if (std::system(plot.c_str()) != 0)
    std::cerr << "study: the plot failed (is python3-matplotlib installed?): " << plot << "\n";
  return (outDir / "study.csv").string();
}

}  // namespace tlsph

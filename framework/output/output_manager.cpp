#include "framework/output/output_manager.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "framework/errors.hpp"
#include "framework/module.hpp"
#include "framework/output/atomic_file.hpp"
#include "framework/output/checkpoint.hpp"
#include "framework/output/history_writer.hpp"
#include "framework/output/pvd_series.hpp"
#include "framework/output/vtu_writer.hpp"

namespace tlsph {

namespace fs = std::filesystem;

struct OutputManager::Impl {
  // Settings of the `output:` section (see schema()).
  bool frames;
  long framesEverySteps;
  Real framesEverySeconds;
  long historyEverySteps;
  bool checkpoint;
  long checkpointEverySteps;

  std::string framesDir;
  HistoryWriter history;
  PvdSeries series;
  long frameIndex = 0;
  Real nextFrameTime = 0.0;  // s; time-triggered frames are due at or after this time
  // The step of the last output of each kind: a forced call at a step that was already written
  // (the end of a run that stops on an output step) must not write it twice.
  long lastFrameStep = -1, lastHistoryStep = -1, lastCheckpointStep = -1;
  std::vector<std::pair<std::string, std::function<ModuleArrays()>>> stateProviders;
  std::vector<std::function<void(const Scene&, HistoryRow&)>> historyProviders;

  explicit Impl(const std::string& dir) : history((fs::path(dir) / "history.csv").string()) {}

  static bool every(long step, long n) { return n > 0 && step % n == 0; }

  bool frameDue(const Scene& scene, bool force) const {
    if (!frames || scene.step == lastFrameStep) return false;
    // The relative tolerance absorbs the rounding of t accumulated over many steps.
    bool timeDue = framesEverySeconds > 0 &&
                   scene.time >= nextFrameTime - 1e-9 * framesEverySeconds;
    return force || every(scene.step, framesEverySteps) || timeDue;
  }
};

Schema OutputManager::schema() {
  Schema s("output",
           "What a run writes under its output directory, and how often: ParaView frames "
           "(frames/<body>_<frame>.vtu and frames/series.pvd), history.csv, checkpoint.h5 and "
           "summary.json. The initial state and the final state are always written.");
  s.boolean("frames", "write ParaView frames of every body (frames/*.vtu, frames/series.pvd)")
      .defaultValue("true");
  s.integer("frames_every_steps",
            "write a frame every this many steps; 0 = not by step count (only by "
            "frames_every_seconds and at the start and end)")
      .defaultValue("100")
      .atLeast(0);
  s.real("frames_every_seconds", "s",
         "write a frame each time the simulated time passes a multiple of this interval; "
         "0 = not by time. With frames_every_steps, a frame is written when either is due")
      .defaultValue("0")
      .nonNegative();
  s.integer("history_every_steps",
            "append a row to history.csv every this many steps; 0 = only at the start and end")
      .defaultValue("10")
      .atLeast(0);
  s.boolean("checkpoint", "write checkpoint.h5 (the full state, for restarts and inspection)")
      .defaultValue("true");
  s.integer("checkpoint_every_steps",
            "rewrite checkpoint.h5 every this many steps; 0 = only at the end of the run")
      .defaultValue("0")
      .atLeast(0);
  return s;
}

OutputManager::OutputManager(const Input& section, std::string outDir)
    : impl_(std::make_unique<Impl>(outDir)), dir_(std::move(outDir)) {
  const Input in = section.validated(schema());
  impl_->frames = in.boolean("frames");
  impl_->framesEverySteps = in.integer("frames_every_steps");
  impl_->framesEverySeconds = in.real("frames_every_seconds");
  impl_->historyEverySteps = in.integer("history_every_steps");
  impl_->checkpoint = in.boolean("checkpoint");
  impl_->checkpointEverySteps = in.integer("checkpoint_every_steps");
  impl_->framesDir = (fs::path(dir_) / "frames").string();
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw InputError("cannot create the output directory '" + dir_ + "': " + ec.message());
}

OutputManager::~OutputManager() = default;

void OutputManager::addModuleState(std::string module, std::function<ModuleArrays()> provider) {
  impl_->stateProviders.emplace_back(std::move(module), std::move(provider));
}

void OutputManager::addHistoryColumns(std::function<void(const Scene&, HistoryRow&)> provider) {
  impl_->historyProviders.push_back(std::move(provider));
}

void OutputManager::afterStep(const Scene& scene,
                              const std::vector<std::unique_ptr<Module>>& modules, bool force) {
  Impl& o = *impl_;
  if (o.frameDue(scene, force)) writeFrame(scene);
  if (scene.step != o.lastHistoryStep && (force || Impl::every(scene.step, o.historyEverySteps)))
    writeHistory(scene, modules);
  if (o.checkpoint && scene.step != o.lastCheckpointStep &&
      (force || (scene.step > 0 && Impl::every(scene.step, o.checkpointEverySteps))))
    writeCheckpoint(scene);
}

void OutputManager::writeFrame(const Scene& scene) {
  Impl& o = *impl_;
  std::error_code ec;
  fs::create_directories(o.framesDir, ec);  // lazily: a run without frames has no frames/
  if (ec)
    throw std::runtime_error("cannot create the frames directory '" + o.framesDir +
                             "': " + ec.message());
  char number[32];
  std::snprintf(number, sizeof number, "%06ld", o.frameIndex);
  for (std::size_t b = 0; b < scene.bodies.size(); ++b) {
    const Body& body = *scene.bodies[b];
    const std::string file = body.name() + "_" + number + ".vtu";
    writeVtu((fs::path(o.framesDir) / file).string(), body.fields, scene.time);
    o.series.add({scene.time, static_cast<int>(b), body.name(), file});
  }
  o.series.write((fs::path(o.framesDir) / "series.pvd").string());
  ++o.frameIndex;
  o.lastFrameStep = scene.step;
  if (o.framesEverySeconds > 0)
    o.nextFrameTime =
        (std::floor(scene.time / o.framesEverySeconds + 1e-9) + 1.0) * o.framesEverySeconds;
}

void OutputManager::writeHistory(const Scene& scene,
                                 const std::vector<std::unique_ptr<Module>>& modules) {
  impl_->history.write(scene.time, scene.step, historyRow(scene, modules));
  impl_->lastHistoryStep = scene.step;
}

HistoryRow OutputManager::historyRow(const Scene& scene,
                                     const std::vector<std::unique_ptr<Module>>& modules) const {
  HistoryRow row;
  for (const auto& m : modules) m->recordHistory(scene, row);
  recordTools(scene, row);
  for (const auto& provider : impl_->historyProviders) provider(scene, row);
  return row;
}

void OutputManager::recordTools(const Scene& scene, HistoryRow& row) {
  for (const auto& tool : scene.tools) {
    const std::string& t = tool->name();
    const char* axis[3] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c) row.set(t + "_force_" + axis[c], "N", tool->force(c));
    for (int c = 0; c < 3; ++c)
      row.set(t + "_displacement_" + axis[c], "m", tool->displacement()(c));
    row.set(t + "_work", "J", tool->work);
  }
}

void OutputManager::saveState(ModuleArrays& state) const {
  StateWriter w(state);
  w.put("frame_index", impl_->frameIndex);
  w.put("next_frame_time", impl_->nextFrameTime);
  w.put("last_frame_step", impl_->lastFrameStep);
  w.put("last_history_step", impl_->lastHistoryStep);
}

void OutputManager::resume(const ModuleArrays& state, const Scene& scene,
                           const std::vector<std::unique_ptr<Module>>& modules) {
  Impl& o = *impl_;
  const StateReader r(state, "the outputs");
  o.frameIndex = r.integer("frame_index");
  o.nextFrameTime = r.real("next_frame_time");
  o.lastFrameStep = r.integer("last_frame_step");
  o.lastHistoryStep = r.integer("last_history_step");
  o.lastCheckpointStep = scene.step;
  // First: it may refuse (the columns this run writes are not the file's), changing nothing.
  const HistoryRow columns = historyRow(scene, modules);
  o.history.resume(scene.step, &columns);
  for (const std::string& dir : {dir_, o.framesDir}) removeStaleTemporaries(dir);
  // Frames are numbered <body>_<frame>.vtu: keep those before the checkpoint's frame index.
  const std::string pvd = (fs::path(o.framesDir) / "series.pvd").string();
  const PvdSeries old = PvdSeries::read(pvd);
  PvdSeries kept;
  for (const auto& d : old.dataSets()) {
    const auto us = d.file.rfind('_'), dot = d.file.rfind(".vtu");
    long number = -1;
    if (us != std::string::npos && dot != std::string::npos && dot > us + 1)
      number = std::strtol(d.file.substr(us + 1, dot - us - 1).c_str(), nullptr, 10);
    if (number >= 0 && number < o.frameIndex) {
      kept.add(d);
    } else {
      std::error_code ec;
      fs::remove(fs::path(o.framesDir) / d.file, ec);  // written after the checkpoint
    }
  }
  o.series = kept;
  if (fs::exists(pvd)) o.series.write(pvd);
}

void OutputManager::writeCheckpoint(const Scene& scene) {
  ModuleState state;
  saveState(state["output"]);
  for (const auto& [module, provider] : impl_->stateProviders) {
    ModuleArrays arrays = provider();
    state[module].merge(arrays);
  }
  tlsph::writeCheckpoint(checkpointPath(), scene, state);
  impl_->lastCheckpointStep = scene.step;
}

void OutputManager::writeSummary(const nlohmann::json& summary) {
  writeTextAtomically((fs::path(dir_) / "summary.json").string(), summary.dump(2) + "\n");
}

bool OutputManager::writesCheckpoints() const { return impl_->checkpoint; }

std::string OutputManager::checkpointPath() const {
  return (fs::path(dir_) / "checkpoint.h5").string();
}

long OutputManager::framesWritten() const { return impl_->frameIndex; }

}  // namespace tlsph

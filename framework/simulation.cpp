#include "framework/simulation.hpp"

#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "coupling/coupling_manager.hpp"
#include "framework/case_schema.hpp"
#include "framework/morton_order.hpp"
#include "framework/output/checkpoint.hpp"
#include "framework/output/output_folder.hpp"
#include "framework/output/output_manager.hpp"

namespace tlsph {

namespace {

std::atomic<int> interruptSignal{0};
extern "C" void onInterrupt(int sig) { interruptSignal = sig; }
std::atomic<int> checkpointRequest{0};
extern "C" void onCheckpointRequest(int) { checkpointRequest = 1; }

// Rejects particle files with coincident or overlapping particles: two particles closer than
// half a spacing would have nearly identical kernel sums and a meaningless volume.
void checkOverlap(const ParticleCloud& cloud, Real spacing, const Input& where) {
  const NeighbourGraph g = NeighbourGraph::build(cloud.X, 0.5 * spacing);
  for (Index i = 0; i < static_cast<Index>(g.numParticles()); ++i)
    if (g.degree(i) > 0) {
      const Index j = g.neighbours[g.begin(i)];
      std::ostringstream os;
      os << "particles " << i << " and " << j << " at distance " << (cloud.X[i] - cloud.X[j]).norm()
         << " m (duplicate or overlapping)";
      where.fail("geometry", os.str(),
                 "particles at least half a spacing (" + std::to_string(0.5 * spacing) +
                     " m) apart");
    }
}

}  // namespace

Simulation::Simulation(const Input& root) {
  const auto setupStart = std::chrono::steady_clock::now();
  case_ = root.validated(caseSchema());
  caseName_ = std::filesystem::path(root.file()).stem().string();
  buildMaterialsAndBodies(case_);

  // Modules in the order the case lists them; fields are declared in their constructors.
  const Input mods = case_.section("modules").validated(modulesSchema());
  for (const auto& kv : mods.node()) {
    const std::string name = kv.first.as<std::string>();
    modules_.push_back(ModuleRegistry::instance().create(mods.section(name), scene_, name));
  }
  if (modules_.empty())
    case_.fail("modules", "no module", "at least one module, e.g. mechanics: {} or thermal: {}");
  coupling_ = std::make_unique<CouplingManager>(case_.section("coupling"), scene_, modules_);
  for (auto& m : modules_) m->initialize(scene_);
  coupling_->initialize(scene_);

  const std::vector<Input> rawMetrics = case_.sectionList("metrics");
  std::set<std::string> metricTypes;
  for (const auto& m : rawMetrics) {
    // Two of a type write the same summary.json entry: the second replaced the first.
    if (!metricTypes.insert(m.typeName()).second)
      m.fail("type", "'" + m.typeName() + "' a second time",
             "each metric type once (both would write the same summary.json metrics entry)");
    metrics_.push_back(MetricRegistry::instance().create(m, scene_));
  }
  // A metric that reads other history columns (the forging metric reads the dies' reaction
  // forces) would find one missing only at the first history row, after the first frame is
  // written: record one row of the initial state now, and drop it.
  // The same row finds two columns of one name (a tool named "tool" and the total tool_work).
  HistoryRow probe;
  try {
    for (const auto& m : modules_) m->recordHistory(scene_, probe);
    OutputManager::recordTools(scene_, probe);
    coupling_->recordHistory(scene_, probe);
  } catch (const SetupError& e) {
    throw InputError(case_.file() + ": " + e.what());
  }
  for (std::size_t i = 0; i < metrics_.size(); ++i) {
    try {
      metrics_[i]->recordHistory(scene_, probe);
    } catch (const SetupError& e) {
      throw InputError(rawMetrics[i].where() + ": " + rawMetrics[i].path() + ": " + e.what());
    }
  }

  const Input time = case_.section("time").validated(timeSchema());
  startTime_ = time.real("start");
  endTime_ = time.real("end");
  if (!(endTime_ > startTime_))
    time.fail("end", std::to_string(endTime_) + " s",
              "an end time after the start time (" + std::to_string(startTime_) + " s)");
  maxSteps_ = time.integer("max_steps");
  // The run loop calls a step that would need over 1e12 steps to time.end a collapse; at the
  // first step that is the input's doing (a time.end of a million seconds on a microsecond
  // step), so it is refused here, before anything runs.
  if (maxSteps_ == 0) {
    const Real dt = coupling_->stepEstimate(scene_);
    if (std::isfinite(dt) && dt > 0.0 && (endTime_ - startTime_) / dt > 1e12) {
      std::ostringstream found, expected;
      found << endTime_ << " s, about " << (endTime_ - startTime_) / dt << " steps of the first "
            << "step " << dt << " s";
      for (const auto& m : modules_) {
        const std::string why = m->describeStableStep(scene_);
        if (!why.empty()) found << " (" << why << ")";
      }
      expected << "a time.end within 1e12 steps (before " << startTime_ + 1e12 * dt
               << " s), or time.max_steps to bound the run";
      time.fail("end", found.str(), expected.str());
    }
  }
  progressInterval_ = time.real("progress_every_seconds");
  scene_.time = startTime_;
  // Validate the output section now, so that a bad key stops the run before anything is written.
  output_ = case_.section("output");
  output_.validated(OutputManager::schema());
  setupSeconds_ =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - setupStart).count();
}

Simulation::~Simulation() = default;

void Simulation::buildMaterialsAndBodies(const Input& root) {
  std::map<std::string, Input> materials;
  for (const auto& raw : root.sectionList("materials")) {
    Input m = raw.validated(Body::materialSchema());
    const std::string name = m.string("name");
    if (materials.count(name)) m.fail("name", "'" + name + "' again", "a unique material name");
    materials.emplace(name, m);
  }
  for (const auto& raw : root.sectionList("bodies")) {
    const Input b = raw.validated(bodySchema());
    const std::string name = b.string("name");
    for (const auto& other : scene_.bodies)
      if (other->name() == name) b.fail("name", "'" + name + "' again", "a unique body name");
    auto mat = materials.find(b.string("material"));
    if (mat == materials.end()) {
      std::string known;
      for (const auto& [k, v] : materials) known += (known.empty() ? "" : ", ") + k;
      b.fail("material", "'" + b.string("material") + "'", "a material name: one of " + known);
    }
    const Real spacing = b.real("spacing");
    auto geometry = GeometryRegistry::instance().create(b.section("geometry"));
    const Real estimate = geometry->volume() / (spacing * spacing * spacing);
    if (estimate > b.real("max_particles"))
      b.fail("spacing", std::to_string(spacing) + " m, which would create about " +
                            std::to_string(static_cast<long long>(estimate)) + " particles",
             "at most max_particles = " + std::to_string(static_cast<long long>(
                                              b.real("max_particles"))) +
                 " particles (raise max_particles if this is intended)");
    ParticleCloud cloud = geometry->fill(spacing);
    if (cloud.X.empty())
      b.fail("geometry", "a shape with no particle at spacing " + std::to_string(spacing) + " m",
             "a shape larger than the spacing");
    // Lattice fills are renumbered along a Morton curve for cache locality (morton_order.hpp);
    // a particle file keeps its order, so that output particle i is the file's row i.
    if (b.section("geometry").typeName() == "file")
      checkOverlap(cloud, spacing, b);
    else
      sortAlongMortonCurve(cloud, spacing);
    auto body = std::make_unique<Body>(name, std::move(cloud), spacing, b.real("smoothing_ratio"),
                                       kernelTypeFromName(b.string("kernel")), mat->second,
                                       b.real("initial_temperature"));
    body->initialVelocity = b.vec3("initial_velocity");
    for (const auto& rawSet : b.sectionList("sets")) {
      const Input s = rawSet.validated(particleSetSchema());
      if (s.string("name") == "all")
        s.fail("name", "'all'", "another name ('all' is every particle of the body, built in)");
      // A set of that name would silently become the default set of every surface condition
      // (flux, convection, radiation, contact), which act on the body's surface unless told
      // otherwise.
      if (s.string("name") == "surface")
        s.fail("name", "'surface'",
               "another name ('surface' is the body's surface particles, built in: the default "
               "set of the thermal surface conditions)");
      if (body->hasSet(s.string("name")))
        s.fail("name", "'" + s.string("name") + "' again",
               "a set name unique in body '" + name + "'");
      auto region = GeometryRegistry::instance().create(s.section("region"));
      std::vector<Index> members;
      for (Index i = 0; i < static_cast<Index>(body->size()); ++i)
        if (region->contains(body->X()[i])) members.push_back(i);
      if (members.empty())
        s.fail("region", "a region containing no particle of body '" + name + "'",
               "a region that contains particles");
      body->addSet(s.string("name"), std::move(members));
    }
    try {
      body->buildReference();
    } catch (const SetupError& e) {
      throw InputError(b.where() + ": " + b.path() + ": " + e.what());
    }
    scene_.bodies.push_back(std::move(body));
  }
  if (scene_.bodies.empty())
    root.fail("bodies", "an empty list", "at least one body");
  for (const auto& raw : root.sectionList("tools")) {
    auto tool = ToolRegistry::instance().create(raw);
    for (const auto& b : scene_.bodies)
      for (Index i = 0; i < static_cast<Index>(b->size()); ++i) {
        Vec3 n;
        if (tool->signedDistance(b->x()[i], n) < 0.0) {
          std::ostringstream os;
          os << "tool '" << tool->name() << "' overlapping particle " << i << " of body '"
             << b->name() << "' at (" << b->x()[i].transpose() << ") m at the start";
          raw.fail("", os.str(), "tools outside the bodies at t = 0");
        }
      }
    for (const auto& t : scene_.tools)
      if (t->name() == tool->name())
        raw.fail("name", "'" + tool->name() + "' again", "a unique tool name");
    scene_.tools.push_back(std::move(tool));
  }
}

Module* Simulation::module(const std::string& name) const {
  for (const auto& m : modules_)
    if (m->name() == name) return m.get();
  return nullptr;
}

void Simulation::printPlan(std::ostream& os) const {
  // Numbers as given (the stream's precision is not changed: a fixed precision once leaked
  // into every later number, printing time.end 7.5e-5 as 7e-05).
  auto fixed1 = [](double v) {
    std::ostringstream f;
    f << std::fixed << std::setprecision(1) << v;
    return f.str();
  };
  os << "case: " << caseName_ << "\n";
  if (!case_.string("title").empty()) os << "title: " << case_.string("title") << "\n";
  os << "bodies:\n";
  for (const auto& b : scene_.bodies)
    os << "  " << b->name() << ": " << b->size() << " particles, spacing " << b->spacing()
       << " m, h " << b->h() << " m, " << b->graph().numPairs() << " neighbour pairs ("
       << fixed1(static_cast<double>(b->graph().numPairs()) / std::max<std::size_t>(1, b->size()))
       << " per particle)\n";
  if (!scene_.tools.empty()) {
    os << "tools:";
    for (const auto& t : scene_.tools) os << " " << t->name();
    os << "\n";
  }
  coupling_->printPlan(os);
  const Real dt = coupling_->stepEstimate(scene_);
  const Real duration = endTime_ - startTime_;
  os << "time: " << startTime_ << " s to " << endTime_ << " s";
  if (maxSteps_ != 0) os << ", at most " << maxSteps_ << " steps (time.max_steps)";
  os << "\n";
  if (std::isfinite(dt) && dt > 0) {
    double steps = std::ceil(duration / dt);
    if (maxSteps_ != 0) steps = std::min(steps, static_cast<double>(maxSteps_));
    std::ostringstream n;
    n << std::setprecision(3) << steps * static_cast<double>(scene_.particleCount());
    os << "estimated step: " << dt << " s, about " << static_cast<long long>(steps)
       << " steps, " << n.str() << " particle-steps\n";
    printOutputPlan(os, steps, duration);
  }
}

// How much the run will write, from the step estimate: a frames_every_seconds of 1e-12 wrote a
// frame every step, and nothing said so before the disk filled.
void Simulation::printOutputPlan(std::ostream& os, double steps, double duration) const {
  const Input out = output_.validated(OutputManager::schema());
  auto every = [&](const char* key) { return static_cast<double>(out.integer(key)); };
  auto count = [&](double perSteps, double perSeconds) {  // the start and end always
    double n = 2.0;
    if (perSteps > 0) n += std::floor(steps / perSteps);
    if (perSeconds > 0) n += std::floor(duration / perSeconds);
    return static_cast<long long>(std::min(n, steps + 1.0));
  };
  os << "output: ";
  if (out.boolean("frames")) {
    const long long frames = count(every("frames_every_steps"), out.real("frames_every_seconds"));
    os << "about " << frames << " frames of " << scene_.bodies.size() << " bod"
       << (scene_.bodies.size() == 1 ? "y" : "ies");
    if (static_cast<double>(frames) > 0.5 * steps && steps > 100)
      os << " (about one every step: check frames_every_steps / frames_every_seconds)";
  } else {
    os << "no frames";
  }
  os << ", about " << count(every("history_every_steps"), 0.0) << " history rows, ";
  if (!out.boolean("checkpoint"))
    os << "no checkpoint";
  else if (out.integer("checkpoint_every_steps") > 0)
    os << "a checkpoint every " << out.integer("checkpoint_every_steps") << " steps and at the end";
  else
    os << "a checkpoint at the end";
  os << "\n";
}

nlohmann::json Simulation::baseSummary() const {
  nlohmann::json s;
  s["case"] = caseName_;
  s["title"] = case_.string("title");
  s["units"] = "SI";
  s["version"] = TLSPH_VERSION;
  s["threads"] = omp_get_max_threads();
  std::vector<std::string> names;
  for (const auto& m : modules_) names.push_back(m->name());
  s["modules"] = names;
  s["exchanges"] = coupling_->exchangeNames();
  s["particles"] = scene_.particleCount();
  for (const auto& b : scene_.bodies)
    s["bodies"].push_back({{"name", b->name()}, {"particles", b->size()}});
  s["metrics"] = nlohmann::json::object();
  return s;
}

bool Simulation::reachedEnd() const {
  return !(scene_.time < endTime_ - 1e-12 * (endTime_ - startTime_));
}

bool Simulation::finished() const {
  return reachedEnd() || (maxSteps_ != 0 && scene_.step >= maxSteps_);
}

void Simulation::step(Real dt, bool last) {
  coupling_->advance(scene_, dt, last);
  scene_.time += dt;
  ++scene_.step;
  coupling_->checkState(scene_);
}

nlohmann::json Simulation::run(const RunOptions& options) {
  const bool restart = !options.restartFrom.empty();
  if (restart) {
    if (!std::filesystem::is_regular_file(options.restartFrom))
      throw InputError("--restart: no checkpoint file '" + options.restartFrom + "'");
  } else {
    prepareOutputFolder(options.outDir, options.overwrite, options.caseFile);
  }
  OutputManager out(output_, options.outDir);

  // The exchanges' columns (plastic_heat, friction_heat), then the metrics'.
  out.addHistoryColumns(
      [this](const Scene& scene, HistoryRow& row) { coupling_->recordHistory(scene, row); });
  for (const auto& m : metrics_)
    out.addHistoryColumns([&m](const Scene& scene, HistoryRow& row) { m->recordHistory(scene, row); });

  // Restart: the scene, then every module's state, then the outputs, from the checkpoint.
  double previousWall = 0.0;     // wall time of the earlier parts of the run (s)
  std::vector<Real> restarts;    // the steps the run was restarted from
  if (restart) {
    ModuleState state = readCheckpoint(options.restartFrom, scene_);
    if (finished()) {
      std::ostringstream os;
      os << "--restart " << options.restartFrom << ": found a checkpoint at t = " << scene_.time
         << " s, step " << scene_.step << ", where the run is finished (time.end = " << endTime_
         << " s, time.max_steps = " << maxSteps_
         << "); expected a later end (--set time.end=...) or more steps to continue to";
      throw InputError(os.str());
    }
    static const ModuleArrays none;
    auto of = [&](const std::string& owner) -> const ModuleArrays& {
      auto it = state.find(owner);
      return it == state.end() ? none : it->second;
    };
    for (auto& m : modules_) m->restoreState(of(m->name()));
    coupling_->restoreState(of("coupling"));
    const StateReader r(of("simulation"), "the simulation");
    previousWall = r.real("wall_time_s");
    if (r.has("restarts")) restarts = r.array("restarts");
    restarts.push_back(static_cast<Real>(scene_.step));
    out.resume(of("output"), scene_, modules_);
  }
  const auto wallStart = std::chrono::steady_clock::now();
  // The run's wall time includes this process's set-up (particles, neighbour graph, correction
  // matrices, modules): it is part of what a user waits for.
  auto wall = [&] {
    return setupSeconds_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  };
  for (const auto& m : modules_)
    out.addModuleState(m->name(), [&m] {
      ModuleArrays a;
      m->saveState(a);
      return a;
    });
  out.addModuleState("coupling", [this] {
    ModuleArrays a;
    coupling_->saveState(a);
    return a;
  });
  out.addModuleState("simulation", [&] {
    ModuleArrays a;
    StateWriter w(a);
    w.put("wall_time_s", previousWall + wall());
    if (!restarts.empty()) w.put("restarts", restarts);
    return a;
  });

  interruptSignal = 0;
  checkpointRequest = 0;
  auto previousInt = std::signal(SIGINT, onInterrupt);
  auto previousTerm = std::signal(SIGTERM, onInterrupt);
  auto previousUsr1 = std::signal(SIGUSR1, onCheckpointRequest);
  struct RestoreSignals {
    decltype(previousInt) i, t, u;
    ~RestoreSignals() {
      std::signal(SIGINT, i);
      std::signal(SIGTERM, t);
      std::signal(SIGUSR1, u);
    }
  } restore{previousInt, previousTerm, previousUsr1};

  // The time loop's wall time (this process only, as wall_time_since_restart_s), broken down
  // into the coupling manager's sections and the outputs (summary.json `timing`).
  SectionTimer& timer = coupling_->timer();
  const int outputSlot = timer.section("output");
  const auto loopStart = std::chrono::steady_clock::now();
  const long loopFirstStep = scene_.step;  // a restart's loop starts at its checkpoint's step
  auto loopSeconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
  };
  auto output = [&](bool force) {
    const SectionTimer::Scope timed(timer, outputSlot);
    out.afterStep(scene_, modules_, force);
  };

  nlohmann::json summary = baseSummary();
  auto finish = [&](const std::string& status) {
    summary["status"] = status;
    summary["steps"] = scene_.step;
    summary["simulated_time_s"] = scene_.time;
    summary["wall_time_s"] = previousWall + wall();
    summary["setup_time_s"] = setupSeconds_;
    if (restart) {
      summary["restarted_from_step"] = static_cast<long>(restarts.back());
      std::vector<long> steps;
      for (Real s : restarts) steps.push_back(static_cast<long>(s));
      summary["restarts"] = steps;
      summary["wall_time_since_restart_s"] = wall();
    }
    for (const auto& m : modules_) m->writeSummary(summary);
    coupling_->writeSummary(summary);
    // Beside what the modules wrote under `timing` (their own phases).
    const double loop = loopSeconds();
    summary["timing"].update(timer.summary(loop));
    // Throughput of this process's loop: the mechanics benchmarks' unit (issue targets).
    summary["timing"]["particle_steps_per_s"] =
        loop > 0.0 ? static_cast<double>(scene_.particleCount()) *
                         static_cast<double>(scene_.step - loopFirstStep) / loop
                   : 0.0;
  };

  const bool progress = options.showProgress && isatty(STDERR_FILENO);
  double lastProgress = 0.0;
  const Real duration = endTime_ - startTime_;
  // The explicit step has collapsed when it is a millionth of this process's first step, or
  // (without time.max_steps, which bounds the run) when time.end is over 1e12 steps away.
  Real firstStep = 0.0;
  try {
    if (!restart) output(true);  // a restart's step is on disk already
    while (!finished()) {
      Real dt = coupling_->proposeStep(scene_);
      if (firstStep == 0.0) firstStep = dt;
      const bool tooSmall = dt < 1e-6 * firstStep || (maxSteps_ == 0 && dt < 1e-12 * duration);
      if (!(dt > 0.0) || !std::isfinite(dt) || tooSmall) {
        std::ostringstream os;
        os << "step " << scene_.step << ", t = " << scene_.time << " s: the time step collapsed to "
           << dt << " s (first step " << firstStep << " s, time.end " << endTime_ << " s)";
        for (const auto& m : modules_) {
          const std::string why = m->describeStableStep(scene_);
          if (!why.empty()) os << "; " << why;
        }
        os << " (hint: a particle is strongly compressed or moving very fast; check the "
              "material data, contact stiffness and mass scaling)";
        throw InstabilityError(os.str());
      }
      const bool last = scene_.time + dt >= endTime_ - 1e-12 * duration;
      if (last) dt = endTime_ - scene_.time;
      step(dt, last);
      const bool stopping = interruptSignal != 0;
      output(stopping);
      if (checkpointRequest.exchange(0) && !stopping) {
        const SectionTimer::Scope timed(timer, outputSlot);
        out.writeCheckpoint(scene_);
        if (options.showProgress)
          std::fprintf(stderr, "%scheckpoint written at step %ld (t = %.6g s) on request\n",
                       progress ? "\n" : "", scene_.step, scene_.time);
      }
      if (progress && (wall() - lastProgress > progressInterval_)) {
        lastProgress = wall();
        const double done = (scene_.time - startTime_) / duration;
        std::fprintf(stderr, "\rstep %ld  t = %.4g s (%.1f %%)  wall %.1f s  left ~%.0f s   ",
                     scene_.step, scene_.time, 100 * done, lastProgress,
                     done > 0 ? lastProgress * (1 - done) / done : 0.0);
      }
      if (stopping) {
        finish("interrupted");
        summary["signal"] = interruptSignal.load();
        out.writeSummary(summary);
        throw InterruptedError("interrupted by signal " + std::to_string(interruptSignal.load()) +
                               " at step " + std::to_string(scene_.step) + ": " +
                               (out.writesCheckpoints()
                                    ? "checkpoint and summary written"
                                    : "summary written (no checkpoint: output.checkpoint is "
                                      "false, so the run cannot be restarted)"));
      }
    }
    if (progress) std::fprintf(stderr, "\n");
    output(true);
  } catch (const InstabilityError& e) {
    if (progress) std::fprintf(stderr, "\n");
    // The frames and checkpoint on disk are the last good state; the summary says what failed.
    finish("unstable");
    summary["diagnosis"] = e.what();
    out.writeSummary(summary);
    throw;
  } catch (const OutputError& e) {
    if (progress) std::fprintf(stderr, "\n");
    // Every file on disk is a complete earlier version. The summary says what failed, if the
    // file system still takes it (a full disk may not).
    finish("output_failed");
    summary["diagnosis"] = e.what();
    try {
      out.writeSummary(summary);
    } catch (const OutputError&) {
    }
    throw;
  }
  finish("completed");
  // time.max_steps can end a run before time.end: the metrics are then of that earlier state.
  summary["stopped_by"] = reachedEnd() ? "time.end" : "time.max_steps";
  try {
    for (const auto& m : metrics_)
      m->evaluate(scene_, RunInfo{previousWall + wall(), options.outDir}, summary["metrics"]);
  } catch (const std::exception& e) {
    // The run itself is complete and on disk: say so, and what the measurement found wrong.
    summary["metrics_error"] = e.what();
    out.writeSummary(summary);
    throw;
  }
  summary["wall_time_s"] = previousWall + wall();
  if (restart) summary["wall_time_since_restart_s"] = wall();
  out.writeSummary(summary);
  for (const auto& m : metrics_) {
    const std::string r = m->report(summary["metrics"]);
    if (!r.empty()) std::cout << r;
  }
  return summary;
}

}  // namespace tlsph

// The Taylor impact's metric for summary.json: final length H, impact-face diameter D and
// diameter W at 20 % of the initial length, their error against the experiment by the paper's
// eq. 73, and a table beside the paper's two rows (Ba & Gakwaya 2018, Table 1). Measures
// (taylor_metrics.hpp), the others reported beside the chosen one: surface (the rod's reference
// surface carried by the boundary particles' F; the Taylor case's), section (each material
// cross-section as a uniformly filled disc; the schema default, kept so that the stability
// suite's bounds keep their meaning, but it reads the mushroomed impact face too wide) and the
// "centres plus half a spacing" envelope (reads the undeformed 7.6 mm rod as 8.0 mm, 5 %).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>

#include "framework/metric.hpp"
#include "physics/mechanics/taylor_metrics.hpp"

namespace tlsph {
namespace {

TaylorExtent extentOf(const std::string& name) {
  if (name == "deformed") return TaylorExtent::Deformed;
  if (name == "half-spacing") return TaylorExtent::HalfSpacing;
  if (name == "surface") return TaylorExtent::Surface;
  return TaylorExtent::Section;
}
const char* conventionOf(TaylorExtent e) {
  switch (e) {
    case TaylorExtent::Deformed: return "envelope of the half-cubes of the reference spacing mapped by F";
    case TaylorExtent::HalfSpacing: return "envelope of particle centres plus half the reference spacing";
    case TaylorExtent::Section: return "each reference layer of particles as a filled disc (second moment of the centres)";
    case TaylorExtent::Surface: return "the reference surface (layer rims, end faces) carried by each boundary particle's F";
  }
  return "";
}

class TaylorImpactMetric : public Metric {
 public:
  static Schema schema() {
    Schema s("taylor-impact",
             "Final dimensions of a Taylor impact rod measured from the particles (see extent) "
             "and their error against the experiment (paper eq. 73).");
    s.string("body", "the rod");
    s.vec3("axis", "1", "rod axis from the impact face towards the rear")
        .defaultValue("[0, 0, 1]")
        .nonZero();
    s.real("initial_length", "m", "initial length L0 of the rod").positive();
    s.real("fraction", "1", "W is measured at this fraction of L0 from the impact face")
        .defaultValue(0.2).positive().atMost(1.0);
    s.real("experiment_length", "m", "measured final length H").defaultValue(19.8e-3).positive();
    s.real("experiment_face_diameter", "m", "measured impact-face diameter D").defaultValue(13.7e-3)
        .positive();
    s.real("experiment_diameter", "m", "measured diameter W").defaultValue(8.8e-3).positive();
    s.string("extent", "measure: section (each reference layer as a filled disc), surface (the "
                       "reference surface carried by the boundary particles' F), half-spacing "
                       "(envelope of centres plus half a spacing) or deformed (half-cube mapped "
                       "by F)")
        .defaultValue("section").oneOf({"section", "surface", "half-spacing", "deformed"});
    return s;
  }
  TaylorImpactMetric(const Input& in, const Scene& scene)
      : body_(in.string("body")), axis_(in.vec3("axis").normalized()),
        length_(in.real("initial_length")), fraction_(in.real("fraction")),
        experiment_{in.real("experiment_length"), in.real("experiment_face_diameter"),
                    in.real("experiment_diameter")},
        extent_(extentOf(in.string("extent"))) {
    const Body& rod = const_cast<Scene&>(scene).body(body_, in, "body");  // the name, now
    // The rod's reference length along the axis: its particles' centres span it less one
    // spacing. An initial_length or axis that does not match the body would only show after
    // the run, as a wrong error (H against a wrong L0, D across the wrong direction).
    const auto [lo, hi] = rod.referenceExtent(axis_);
    const Real span = rod.size() == 0 ? 0.0 : hi - lo + rod.spacing();
    if (!(std::abs(span - length_) <= rod.spacing())) {
      std::ostringstream found;
      found << length_ << " m, but body '" << body_ << "' is " << span << " m long along axis ("
            << axis_.transpose() << ") (its centres span " << span - rod.spacing()
            << " m, plus one spacing " << rod.spacing() << " m)";
      in.fail("initial_length", found.str(),
              "the rod's length along axis, within one spacing: check initial_length and axis");
    }
  }

  void evaluate(const Scene& scene, const RunInfo& run, nlohmann::json& m) const override {
    const Real wallTime = run.wallTime;
    const Body* body = nullptr;
    for (const auto& b : scene.bodies)
      if (b->name() == body_) body = b.get();
    const TaylorMetrics t = measureTaylorSpecimen(*body, axis_, length_, fraction_, extent_);
    auto& j = m["taylor"];
    j["H_mm"] = 1e3 * t.length;
    j["D_mm"] = 1e3 * t.faceDiameter;
    j["W_mm"] = 1e3 * t.diameterAt;
    j["error_percent"] = 100.0 * t.error(experiment_);
    j["experiment"] = {{"H_mm", 1e3 * experiment_.length},
                       {"D_mm", 1e3 * experiment_.faceDiameter},
                       {"W_mm", 1e3 * experiment_.diameterAt}};
    j["error_formula"] = "(|dW|/W + |dD|/D + |dH|/H) / 3 (Ba & Gakwaya 2018, eq. 73)";
    j["convention"] = conventionOf(extent_);
    // The other measures beside the chosen one, so that a change of measure is visible.
    const std::pair<TaylorExtent, const char*> others[] = {
        {TaylorExtent::HalfSpacing, "half_spacing_envelope"},
        {TaylorExtent::Section, "section"},
        {TaylorExtent::Surface, "surface"}};
    for (const auto& [extent, key] : others) {
      if (extent == extent_) continue;
      const TaylorMetrics e = measureTaylorSpecimen(*body, axis_, length_, fraction_, extent);
      j[key] = {{"H_mm", 1e3 * e.length}, {"D_mm", 1e3 * e.faceDiameter},
                {"W_mm", 1e3 * e.diameterAt}, {"error_percent", 100.0 * e.error(experiment_)}};
    }
    // The profile near the face (first 2 mm, surface measure): D is the face layer's diameter;
    // a larger one just above it would mean the rim rolled over onto the wall.
    nlohmann::json profile = nlohmann::json::array();
    for (const auto& [z, d] : taylorSurfaceProfile(*body, axis_))
      if (z < 2.0e-3) profile.push_back({1e3 * z, 1e3 * d});
    j["surface_profile_mm"] = profile;
    j["wall_time_s"] = wallTime;
    j["particles"] = body->size();
    j["paper"] = {{{"row", "VUEL total Lagrangian"}, {"H_mm", 19.35}, {"D_mm", 13.71},
                   {"W_mm", 8.96}, {"error_percent", 1.39}, {"time_s", 23}, {"particles", 8608}},
                  {{"row", "Abaqus Eulerian SPH"}, {"H_mm", 17.53}, {"D_mm", 13.15},
                   {"W_mm", 9.54}, {"error_percent", 7.96}, {"time_s", 336}, {"particles", 8608}}};
  }

  std::string report(const nlohmann::json& m) const override {
    const auto& j = m.at("taylor");
    std::ostringstream os;
    char line[200];
    std::snprintf(line, sizeof line, "\n%-28s %8s %8s %8s %8s %10s %10s\n", "Taylor impact",
                  "H [mm]", "D [mm]", "W [mm]", "error", "time [s]", "particles");
    os << line;
    std::snprintf(line, sizeof line, "%-28s %8.2f %8.2f %8.2f %8s %10s %10s\n", "experiment",
                  j["experiment"]["H_mm"].get<double>(), j["experiment"]["D_mm"].get<double>(),
                  j["experiment"]["W_mm"].get<double>(), "-", "-", "-");
    os << line;
    std::snprintf(line, sizeof line, "%-28s %8.2f %8.2f %8.2f %7.2f%% %10.1f %10ld\n",
                  "tlsph (this run)", j["H_mm"].get<double>(), j["D_mm"].get<double>(),
                  j["W_mm"].get<double>(), j["error_percent"].get<double>(),
                  j["wall_time_s"].get<double>(), j["particles"].get<long>());
    os << line;
    for (const auto& p : j["paper"]) {
      std::snprintf(line, sizeof line, "%-28s %8.2f %8.2f %8.2f %7.2f%% %10d %10d\n",
                    ("paper: " + p["row"].get<std::string>()).c_str(), p["H_mm"].get<double>(),
                    p["D_mm"].get<double>(), p["W_mm"].get<double>(),
                    p["error_percent"].get<double>(), p["time_s"].get<int>(),
                    p["particles"].get<int>());
      os << line;
    }
    os << "(paper times on 2018 hardware; error by eq. 73 against the experiment)\n";
    return os.str();
  }

 private:
  std::string body_;
  Vec3 axis_;
  Real length_, fraction_;
  TaylorMetrics experiment_;
  TaylorExtent extent_;
};

}  // namespace
TLSPH_REGISTER(MetricRegistry, TaylorImpactMetric, "taylor-impact")
}  // namespace tlsph

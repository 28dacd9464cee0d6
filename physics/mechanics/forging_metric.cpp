// The hot-upsetting metric (cases/hot_forging): a cylinder compressed between two driven end
// faces (velocity boundary conditions), compared with the FEM reference
// (../shared/reference/forging_fem). Every history.csv row gets its probes:
//   forging_height (m)            h = H0 - closing, the closing measured from the driven sets'
//                                 mean axial displacements;
//   forging_die_force (N)         F = (R_bottom - R_top) . axis / 2 from the boundary conditions'
//                                 reactions (the two differ by the body's inertia only);
//   forging_centre_von_mises (Pa), forging_centre_plastic_strain (1),
//   forging_centre_temperature (K)  at the reference centre, by Shepard interpolation with the
//                                 body's kernel over the reference configuration (the FEM's
//                                 "centre" is likewise the mean of its centre element).
// At the end it reads history.csv back (a restarted run's metric covers the whole run), writes
// forging_curves.csv (die force against displacement, mean true stress F h / V0 against true
// strain ln(H0/h), the centre history), and the discrepancies against the reference curves into
// summary.json metrics.forging (definition: reference_curve.hpp and the README):
//   stress_strain_discrepancy_percent   RMS of mean true stress minus the FEM's, at the FEM
//                                       strains, over the FEM peak (100 x rms of
//                                       reference_curve.hpp); max_... the largest difference;
//   temperature_rise_discrepancy_percent  the same for the centre temperature rise against
//                                       true strain (coupled case only).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include "framework/metric.hpp"
#include "framework/output/atomic_file.hpp"
#include "framework/reference_curve.hpp"

namespace tlsph {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHeight = "forging_height";
constexpr const char* kForce = "forging_die_force";
constexpr const char* kVonMises = "forging_centre_von_mises";
constexpr const char* kPlastic = "forging_centre_plastic_strain";
constexpr const char* kTemperature = "forging_centre_temperature";

// A reference file named relative to the case file (as particle files are).
std::string besideCase(const Input& in, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(in.file()).parent_path() / path).string();
}

class ForgingMetric : public Metric {
 public:
  static Schema schema() {
    Schema s("hot-upsetting",
             "Hot upsetting of a cylinder between two driven end faces: die force against "
             "displacement, mean true stress F h / V0 against true strain ln(H0/h), the centre's "
             "von Mises stress, plastic strain and temperature (forging_curves.csv), and their "
             "discrepancies against reference (FEM) curves.");
    s.string("body", "the specimen");
    s.string("top_set", "particle set driven by the top die (moving along -axis)");
    s.string("bottom_set", "particle set driven by the bottom die");
    s.string("top_condition", "name of the top die's velocity boundary condition");
    s.string("bottom_condition", "name of the bottom die's velocity boundary condition");
    s.vec3("axis", "1", "compression axis, from the bottom die to the top die")
        .defaultValue("[0, 0, 1]")
        .nonZero();
    s.vec3("centre", "m", "reference position of the centre probe");
    s.real("initial_height", "m", "initial height H0 of the specimen").positive();
    s.real("initial_diameter", "m", "initial diameter D0 (V0 = pi D0^2 H0 / 4)").positive();
    s.string("reference_force", "FEM force-displacement CSV (columns true_strain, sigma_avg_MPa, "
                                "F_N, reduction_mm), relative to the case file; empty: none")
        .defaultValue("\"\"");
    s.string("reference_centre", "FEM centre-history CSV (columns t_s, T_centre_K, PEEQ_centre, "
                                 "svm_centre_MPa), relative to the case file; empty: none")
        .defaultValue("\"\"");
    s.boolean("compare_temperature", "report the temperature-rise discrepancy (coupled case)")
        .defaultValue(false);
    return s;
  }

  ForgingMetric(const Input& in, const Scene& scene)
      : bodyName_(in.string("body")), topCondition_(in.string("top_condition")),
        bottomCondition_(in.string("bottom_condition")), axis_(in.vec3("axis").normalized()),
        centre_(in.vec3("centre")), H0_(in.real("initial_height")),
        V0_(std::numbers::pi / 4.0 * std::pow(in.real("initial_diameter"), 2) * H0_),
        referenceForce_(besideCase(in, in.string("reference_force"))),
        referenceCentre_(besideCase(in, in.string("reference_centre"))),
        compareTemperature_(in.boolean("compare_temperature")) {
    const Body& body = const_cast<Scene&>(scene).body(bodyName_, in, "body");
    // The dies' faces are on the first and last particle layers: the centres span H0 (the
    // height column and the true strain are measured from it).
    const auto [lo, hi] = body.referenceExtent(axis_);
    if (!(std::abs(hi - lo - H0_) <= body.spacing())) {
      std::ostringstream found;
      found << H0_ << " m, but the particle layers of body '" << bodyName_ << "' along axis ("
            << axis_.transpose() << ") span " << hi - lo << " m";
      in.fail("initial_height", found.str(),
              "the specimen's height along axis, to within a spacing: its first and last "
              "particle layers are on the die faces");
    }
    top_ = body.set(in.string("top_set"), in, "top_set");
    bottom_ = body.set(in.string("bottom_set"), in, "bottom_set");
    for (const auto& [key, file] : {std::pair{"reference_force", referenceForce_},
                                    std::pair{"reference_centre", referenceCentre_}})
      if (!file.empty() && !fs::is_regular_file(file))
        in.fail(key, "'" + file + "' (no such file)", "a CSV file, relative to the case file");
    if (!referenceCentre_.empty() && referenceForce_.empty())
      in.fail("reference_centre", "a centre history without reference_force",
              "reference_force too (its rows tie the reference's time to its true strain)");
    if (compareTemperature_ && referenceCentre_.empty())
      in.fail("compare_temperature", "true without reference_centre",
              "a reference_centre file to compare the temperature with");
    // Centre probe weights: Shepard interpolation of the kernel over the reference positions.
    Real sum = 0.0;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const Real w = body.V()[i] * body.kernel().value((body.X()[i] - centre_).norm());
      if (w > 0.0) {
        probe_.emplace_back(static_cast<Index>(i), w);
        sum += w;
      }
    }
    if (probe_.empty())
      in.fail("centre", "a point with no particle within the kernel support",
              "a point inside the body");
    for (auto& [i, w] : probe_) w /= sum;
    // The reference curves are read now, so that a missing column or an empty file stops the
    // run before it starts rather than after it (and an empty curve cannot reach evaluate).
    auto curve = [&](const char* key, const std::string& file, const char* x, const char* y) {
      Curve c;
      try {
        c = readCurve(file, x, y);
      } catch (const InputError& e) {
        in.fail(key, e.what(), "a reference CSV with the columns the key's help lists");
      }
      if (c.x.size() < 2)
        in.fail(key, "'" + file + "' with " + std::to_string(c.x.size()) + " rows of (" + x +
                         ", " + y + ")",
                "a reference curve of at least two rows");
      return c;
    };
    if (!referenceForce_.empty()) {
      refStress_ = curve("reference_force", referenceForce_, "true_strain", "sigma_avg_MPa");
      for (Real& y : refStress_.y) y *= 1e6;
      refForce_ = curve("reference_force", referenceForce_, "true_strain", "F_N");
    }
    if (!referenceCentre_.empty()) {
      refStrainOfTime_ = curve("reference_force", referenceForce_, "t_s", "true_strain");
      for (const char* col : {"svm_centre_MPa", "PEEQ_centre", "T_centre_K"})
        if (compareTemperature_ || std::string(col) != "T_centre_K")
          refCentre_[col] = curve("reference_centre", referenceCentre_, "t_s", col);
    }
  }

  void recordHistory(const Scene& scene, HistoryRow& row) const override {
    const Body& body = bodyOf(scene);
    auto meanAxial = [&](const std::vector<Index>& set) {
      Real u = 0.0;
      for (Index i : set) u += (body.x()[i] - body.X()[i]).dot(axis_);
      return u / static_cast<Real>(set.size());
    };
    row.set(kHeight, "m", H0_ + meanAxial(top_) - meanAxial(bottom_));
    auto reaction = [&](const std::string& name) {
      Vec3 r;
      for (int c = 0; c < 3; ++c) {
        const std::string column = name + "_reaction_force_" + std::string(1, "xyz"[c]);
        const Real* v = row.find(column);
        if (!v)
          throw SetupError("metric hot-upsetting: no history column '" + column +
                           "': is '" + name + "' the name of a velocity boundary condition?");
        r[c] = *v;
      }
      return r;
    };
    row.set(kForce, "N", 0.5 * (reaction(bottomCondition_) - reaction(topCondition_)).dot(axis_));
    const auto& sigma = body.fields.require<Mat3>("cauchy_stress", "hot-upsetting");
    const auto& ep = body.fields.require<Real>("plastic_strain", "hot-upsetting");
    const auto& T = body.fields.require<Real>("material_temperature", "hot-upsetting");
    Real vm = 0.0, p = 0.0, t = 0.0;
    for (const auto& [i, w] : probe_) {
      const Mat3 dev = sigma[i] - sigma[i].trace() / 3.0 * Mat3::Identity();
      vm += w * std::sqrt(1.5 * dev.squaredNorm());
      p += w * ep[i];
      t += w * T[i];
    }
    row.set(kVonMises, "Pa", vm);
    row.set(kPlastic, "1", p);
    row.set(kTemperature, "K", t);
  }

  void evaluate(const Scene& scene, const RunInfo& run, nlohmann::json& metrics) const override {
    const std::string history = (fs::path(run.outputDirectory) / "history.csv").string();
    auto column = [&](const std::string& name, const std::string& unit) {
      return readCurve(history, "time [s]", name + " [" + unit + "]");
    };
    const Curve h = column(kHeight, "m"), F = column(kForce, "N"), vm = column(kVonMises, "Pa"),
                ep = column(kPlastic, "1"), T = column(kTemperature, "K");
    const Real T0 = T.y.front();
    // The curves against true strain (rows in time order; the strain grows monotonically).
    Curve stress, rise, centreVm, centreEp;
    std::ostringstream csv;
    csv.precision(10);
    csv << "# hot upsetting, tlsph: die force against displacement, mean true stress F h / V0 "
           "against true strain ln(H0/h), centre history (von Mises, plastic strain, "
           "temperature at the reference centre); SI units\n"
           "time [s],displacement [m],height [m],die_force [N],true_strain [1],"
           "mean_true_stress [Pa],centre_von_mises [Pa],centre_plastic_strain [1],"
           "centre_temperature [K]\n";
    for (std::size_t k = 0; k < h.x.size(); ++k) {
      const Real eps = std::log(H0_ / h.y[k]), sbar = F.y[k] * h.y[k] / V0_;
      csv << h.x[k] << "," << H0_ - h.y[k] << "," << h.y[k] << "," << F.y[k] << "," << eps << ","
          << sbar << "," << vm.y[k] << "," << ep.y[k] << "," << T.y[k] << "\n";
      if (!stress.x.empty() && eps <= stress.x.back()) continue;  // keep x increasing
      stress.x.push_back(eps);
      stress.y.push_back(sbar);
      rise.x.push_back(eps);
      rise.y.push_back(T.y[k] - T0);
      centreVm.x.push_back(eps);
      centreVm.y.push_back(vm.y[k]);
      centreEp.x.push_back(eps);
      centreEp.y.push_back(ep.y[k]);
    }
    writeTextAtomically((fs::path(run.outputDirectory) / "forging_curves.csv").string(), csv.str());

    auto& j = metrics["forging"];
    j["final_height_mm"] = 1e3 * h.y.back();
    j["final_true_strain"] = stress.x.back();
    j["final_die_force_kN"] = 1e-3 * F.y.back();
    j["peak_mean_true_stress_MPa"] = 1e-6 * *std::max_element(stress.y.begin(), stress.y.end());
    j["final_centre_plastic_strain"] = ep.y.back();
    j["final_centre_temperature_rise_K"] = T.y.back() - T0;
    j["curves_file"] = "forging_curves.csv";
    j["discrepancy_definition"] =
        "SPH curve interpolated at the reference abscissae inside its range; rms: "
        "sqrt(mean (y - y_ref)^2) / max |y_ref|, max: max |y - y_ref| / max |y_ref|, in %";
    auto put = [&](const std::string& name, const CurveDiscrepancy& d) {
      j[name + "_discrepancy_percent"] = 100.0 * d.rms;
      j[name + "_max_discrepancy_percent"] = 100.0 * d.max;
      j[name + "_reference_points"] = {{"covered", d.covered}, {"total", d.points}};
    };
    if (!referenceForce_.empty()) {
      put("stress_strain", discrepancy(stress, refStress_));
      j["reference_final_die_force_kN"] = 1e-3 * refForce_.y.back();
      j["reference_peak_mean_true_stress_MPa"] =
          1e-6 * *std::max_element(refStress_.y.begin(), refStress_.y.end());
    }
    if (!referenceCentre_.empty()) {
      // The centre histories are against time in the reference; its time and true strain are
      // tied by the prescribed closing speed, taken from the force file's rows (same times).
      auto againstStrain = [&](const std::string& col, Real scale, Real offset) {
        const Curve& c = refCentre_.at(col);
        Curve out;
        for (std::size_t k = 0; k < c.x.size(); ++k) {
          const Real eps = refStrainOfTime_.at(c.x[k]);
          if (!std::isfinite(eps) || (!out.x.empty() && eps <= out.x.back())) continue;
          out.x.push_back(eps);
          out.y.push_back(scale * c.y[k] + offset);
        }
        return out;
      };
      put("centre_von_mises", discrepancy(centreVm, againstStrain("svm_centre_MPa", 1e6, 0.0)));
      put("centre_plastic_strain", discrepancy(centreEp, againstStrain("PEEQ_centre", 1.0, 0.0)));
      if (compareTemperature_) {
        const Curve refT = againstStrain("T_centre_K", 1.0, -T0);
        put("temperature_rise", discrepancy(rise, refT));
        if (!refT.y.empty()) j["reference_final_centre_temperature_rise_K"] = refT.y.back();
      }
    }
    // Quasi-staticity: the largest kinetic/internal energy ratio, over the whole run and past a
    // true strain of 0.01 (after the elastic start-up transient of the sudden die motion).
    const Curve ratio = column("kinetic_internal_ratio", "1");
    Real ratioMax = 0.0, ratioLate = 0.0;
    for (std::size_t k = 1; k < ratio.x.size() && k < h.y.size(); ++k) {
      ratioMax = std::max(ratioMax, ratio.y[k]);
      if (std::log(H0_ / h.y[k]) > 0.01) ratioLate = std::max(ratioLate, ratio.y[k]);
    }
    j["max_kinetic_internal_ratio"] = ratioMax;
    j["max_kinetic_internal_ratio_past_1pct_strain"] = ratioLate;
    j["wall_time_s"] = run.wallTime;
    j["particles"] = bodyOf(scene).size();
  }

  std::string report(const nlohmann::json& m) const override {
    const auto& j = m.at("forging");
    std::ostringstream os;
    char line[200];
    auto num = [&](const char* key) { return j.contains(key) ? j[key].get<double>() : NAN; };
    std::snprintf(line, sizeof line,
                  "\nHot upsetting at true strain %.3f: die force %.2f kN (FEM %.2f), peak mean "
                  "true stress %.1f MPa (FEM %.1f)\n",
                  num("final_true_strain"), num("final_die_force_kN"),
                  num("reference_final_die_force_kN"), num("peak_mean_true_stress_MPa"),
                  num("reference_peak_mean_true_stress_MPa"));
    os << line;
    std::snprintf(line, sizeof line,
                  "discrepancy (RMS / FEM peak): stress-strain %.2f %% (paper 1.31 %%)",
                  num("stress_strain_discrepancy_percent"));
    os << line;
    // Without compare_temperature (the isothermal case) there is no temperature comparison.
    if (j.contains("temperature_rise_discrepancy_percent")) {
      std::snprintf(line, sizeof line,
                    ", centre temperature rise %.2f %% (paper 5.17 %%); centre temperature rise "
                    "%.1f K (FEM %.1f)",
                    num("temperature_rise_discrepancy_percent"),
                    num("final_centre_temperature_rise_K"),
                    num("reference_final_centre_temperature_rise_K"));
      os << line;
    }
    os << "\n";
    return os.str();
  }

 private:
  const Body& bodyOf(const Scene& scene) const {
    for (const auto& b : scene.bodies)
      if (b->name() == bodyName_) return *b;
    throw SetupError("metric hot-upsetting: no body '" + bodyName_ + "'");
  }

  std::string bodyName_, topCondition_, bottomCondition_;
  Vec3 axis_, centre_;
  Real H0_, V0_;
  std::string referenceForce_, referenceCentre_;
  bool compareTemperature_;
  // Reference curves (SI): mean true stress and die force against true strain, true strain
  // against time, and the centre histories against time by column name.
  Curve refStress_, refForce_, refStrainOfTime_;
  std::map<std::string, Curve> refCentre_;
  std::vector<Index> top_, bottom_;
  std::vector<std::pair<Index, Real>> probe_;
};

}  // namespace
TLSPH_REGISTER(MetricRegistry, ForgingMetric, "hot-upsetting")
}  // namespace tlsph

// Metric `conduction-slab`: the temperatures of a slab whose two faces are held at T0 from a
// uniform start T1 (sides adiabatic), against the Fourier series (Carslaw & Jaeger, §3.3)
//   T(x, t) = T0 + (T1 - T0) sum_{n odd} 4/(n pi) sin(n pi x/L) exp(-n^2 pi^2 alpha t / L^2),
// alpha = k / (rho c) of the body's material (constant properties), x measured along `axis`
// from the face at `face`. Written to summary.json metrics.conduction_slab: the L2 error over
// the particles relative to |T1 - T0| and relative to the amplitude left at the end (the
// stricter measure once the solution has decayed), and the largest pointwise error.
#include <cmath>
#include <numbers>
#include <sstream>

#include "framework/metric.hpp"
#include "physics/thermal/thermal_material.hpp"

namespace tlsph {
namespace {

class SlabConductionMetric : public Metric {
 public:
  static Schema schema() {
    Schema s("conduction-slab",
             "Error of a slab's temperatures against the Fourier series of the slab with both "
             "faces held at face_temperature from a uniform initial_temperature (sides "
             "adiabatic, constant properties).");
    s.string("body", "the slab");
    s.vec3("axis", "1", "slab normal").defaultValue("[1, 0, 0]").nonZero();
    s.real("face", "m", "position of the first face along the axis").defaultValue(0.0);
    s.real("thickness", "m", "distance L between the faces").positive();
    s.real("face_temperature", "K", "temperature T0 held at both faces").positive();
    s.real("initial_temperature", "K", "uniform initial temperature T1").positive();
    s.real("start_time", "s", "time at which the slab was uniform").defaultValue(0.0);
    return s;
  }
  SlabConductionMetric(const Input& in, const Scene& scene)
      : body_(in.string("body")),
        axis_(in.vec3("axis").normalized()),
        face_(in.real("face")),
        L_(in.real("thickness")),
        T0_(in.real("face_temperature")),
        T1_(in.real("initial_temperature")),
        start_(in.real("start_time")) {
    const Body& body = const_cast<Scene&>(scene).body(body_, in, "body");
    // Checked now, not at the end of the run, where evaluate reads the field.
    if (!body.fields.has("temperature"))
      in.fail("body", "'" + body_ + "', which has no temperature field",
              "a body the thermal module acts on");
    if (!(T1_ != T0_))
      in.fail("face_temperature", "the initial_temperature (" + std::to_string(T1_) + " K)",
              "a face temperature different from it (the error is a fraction of their "
              "difference)");
    // The faces are particle layers (the series is compared at the centres): the first layer
    // at `face`, the last at face + thickness, each to within half a spacing.
    const auto [lo, hi] = body.referenceExtent(axis_);
    const Real tol = 0.5 * body.spacing();
    auto dimension = [&](const char* key, Real given, Real actual, const char* what) {
      if (std::abs(given - actual) <= tol) return;
      std::ostringstream found, expected;
      found << given << " m, but the particle layers of body '" << body_ << "' along axis ("
            << axis_.transpose() << ") " << what << " " << actual << " m";
      expected << "the slab's " << key << ", to within half a spacing (" << tol
               << " m): the faces are its first and last particle layers";
      in.fail(key, found.str(), expected.str());
    };
    dimension("face", face_, lo, "start at");
    dimension("thickness", L_, hi - lo, "span");
    const ThermalMaterial m = ThermalMaterial::of(body, "conduction-slab");
    if (!m.constantProperties())
      in.fail("body", "'" + body_ + "' with temperature-dependent properties",
              "a body with constant conductivity and specific heat (the series is linear)");
    alpha_ = m.conductivity(T1_) / (body.density() * m.specificHeat(T1_));
  }

  void evaluate(const Scene& scene, const RunInfo&, nlohmann::json& metrics) const override {
    const Body& body = *std::find_if(scene.bodies.begin(), scene.bodies.end(), [&](const auto& b) {
                          return b->name() == body_;
                        })->get();
    const auto& T = body.fields.require<Real>("temperature", "conduction-slab");
    const Real t = scene.time - start_;
    Real e2 = 0.0, emax = 0.0, amplitude = 0.0;
    for (std::size_t i = 0; i < body.size(); ++i) {
      const Real exact = series((body.X()[i].dot(axis_) - face_), t);
      const Real d = T[i] - exact;
      e2 += d * d;
      emax = std::max(emax, std::abs(d));
      amplitude = std::max(amplitude, std::abs(exact - T0_));
    }
    const Real l2 = std::sqrt(e2 / static_cast<Real>(body.size()));
    const Real range = std::abs(T1_ - T0_);
    nlohmann::json& j = metrics["conduction_slab"];
    j["l2_error_K"] = l2;
    j["max_error_K"] = emax;
    j["error_of_range"] = l2 / range;
    j["error_of_amplitude"] = amplitude > 0.0 ? l2 / amplitude : 0.0;
    j["amplitude_left_K"] = amplitude;
    j["fourier_number"] = alpha_ * t / (L_ * L_);
    j["reference"] = "Fourier series, slab with fixed faces (Carslaw & Jaeger 3.3), 400 terms";
  }

 private:
  // 400 odd terms: the truncation is below 1e-6 of the range for Fourier numbers >= 0.01.
  Real series(Real x, Real t) const {
    const Real pi = std::numbers::pi;
    Real s = 0.0;
    for (int n = 1; n < 800; n += 2)
      s += 4.0 / (n * pi) * std::sin(n * pi * x / L_) *
           std::exp(-n * n * pi * pi * alpha_ * t / (L_ * L_));
    return T0_ + (T1_ - T0_) * s;
  }

  std::string body_;
  Vec3 axis_;
  Real face_, L_, T0_, T1_, start_;
  Real alpha_ = 0.0;
};

}  // namespace
TLSPH_REGISTER(MetricRegistry, SlabConductionMetric, "conduction-slab")
}  // namespace tlsph

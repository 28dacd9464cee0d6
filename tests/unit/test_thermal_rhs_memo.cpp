// The right-hand side memo of the ARKStep integrators (physics/thermal/rhs_memo.hpp): what it
// keeps, and that an integrator using it gives bit for bit the answer it gives without it,
// which is the analytic solution of the ODE, with fewer evaluations.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "framework/input.hpp"
#include "physics/thermal/rhs_memo.hpp"
#include "physics/thermal/thermal_integrator.hpp"

namespace tlsph {
namespace {

Input yaml(const std::string& text) {
  return Input(YAML::Load(text), std::make_shared<InputSource>(InputSource{"<test>", {}, {}}),
               "integrator");
}

// Requirement: the memo answers for the two most recently used states, compared bit for bit
// (a state that differs in one bit, or 0.0 against -0.0, is a different state), and clear()
// forgets both. Reference: the definition in rhs_memo.hpp.
TEST(RhsMemo, KeepsTheTwoMostRecentlyUsedStatesBitForBit) {
  RhsMemo memo;
  memo.reset(3);
  const Real y1[3] = {1.0, 2.0, 3.0}, g1[3] = {-1.0, -2.0, -3.0};
  const Real y2[3] = {1.0, 2.0, 0.0}, g2[3] = {4.0, 5.0, 6.0};
  const Real y3[3] = {7.0, 8.0, 9.0}, g3[3] = {0.5, 0.25, 0.125};
  Real out[3];
  EXPECT_FALSE(memo.lookup(y1, out));  // empty after reset
  memo.store(y1, g1);
  memo.store(y2, g2);
  ASSERT_TRUE(memo.lookup(y1, out));  // y1 is now the most recently used
  EXPECT_EQ(out[0], g1[0]);
  EXPECT_EQ(out[2], g1[2]);
  memo.store(y3, g3);  // replaces y2, the least recently used
  EXPECT_FALSE(memo.lookup(y2, out));
  ASSERT_TRUE(memo.lookup(y1, out));
  EXPECT_EQ(out[1], g1[1]);
  ASSERT_TRUE(memo.lookup(y3, out));
  EXPECT_EQ(out[1], g3[1]);
  const Real y3next[3] = {7.0, 8.0, std::nextafter(9.0, 10.0)};
  EXPECT_FALSE(memo.lookup(y3next, out));
  const Real negativeZero[3] = {1.0, 2.0, -0.0};
  memo.store(y2, g2);
  EXPECT_FALSE(memo.lookup(negativeZero, out));
  EXPECT_TRUE(memo.lookup(y2, out));
  memo.clear();
  EXPECT_FALSE(memo.lookup(y2, out));
  EXPECT_FALSE(memo.lookup(y3, out));
}

// C dT/dt = -A T + b on a chain of n nodes: A = k times the path-graph Laplacian (adiabatic
// ends), C = c I, b a fixed source profile. It counts the evaluations it really does, and
// says it is autonomous or not as told (so the same integrator runs with and without memo).
class ChainRhs : public ThermalRhs {
 public:
  ChainRhs(int n, bool autonomous) : n_(n), autonomous_(autonomous), b_(n) { setSource(1.0); }
  // b_i = a 50 sin(3 i / n) W: the problem a window is given (frozen over it).
  void setSource(Real a) {
    for (int i = 0; i < n_; ++i) b_[i] = a * 50.0 * std::sin(3.0 * i / n_);
  }
  std::size_t size() const override { return static_cast<std::size_t>(n_); }
  void rhs(Real, const Real* T, Real* g) override {
    ++evaluations;
    conduct(T, g);
    for (int i = 0; i < n_; ++i) g[i] += b_[i] / c_;
  }
  void rhsImplicit(Real, const Real* T, Real* g) override {
    ++evaluations;
    conduct(T, g);
  }
  void rhsExplicit(Real, const Real*, Real* g) override {
    ++evaluations;
    for (int i = 0; i < n_; ++i) g[i] = b_[i] / c_;
  }
  void jacobianTimes(Real, const Real*, const Real* v, Real* Jv) override { conduct(v, Jv); }
  void jacobianDiagonal(Real, const Real*, Real* d) override {
    for (int i = 0; i < n_; ++i) d[i] = -k_ * ((i > 0) + (i < n_ - 1)) / c_;
  }
  void pairwiseOperator(Real, const Real*, Eigen::SparseMatrix<Real>& A1) override {
    A1 = matrix().sparseView();
  }
  void capacity(const Real*, Real* C) override { std::fill(C, C + n_, c_); }
  Real explicitStableStep(const Real*) override { return c_ / (2.0 * k_); }
  bool linear() const override { return true; }
  bool autonomous() const override { return autonomous_; }
  std::string describe(std::size_t i) const override { return "node " + std::to_string(i); }

  Eigen::MatrixXd matrix() const {  // A
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n_, n_);
    for (int i = 0; i + 1 < n_; ++i) {
      A(i, i) += k_;
      A(i + 1, i + 1) += k_;
      A(i, i + 1) -= k_;
      A(i + 1, i) -= k_;
    }
    return A;
  }
  // T(t) from T(0) by the eigen decomposition A = Q diag(lambda) Q^T.
  Eigen::VectorXd exact(const Eigen::VectorXd& T0, Real t) const {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(matrix());
    const Eigen::MatrixXd& Q = eig.eigenvectors();
    const Eigen::VectorXd a = Q.transpose() * T0;
    const Eigen::VectorXd s = Q.transpose() * Eigen::Map<const Eigen::VectorXd>(b_.data(), n_);
    Eigen::VectorXd out(n_);
    for (int m = 0; m < n_; ++m) {
      const Real lambda = eig.eigenvalues()[m] / c_;
      const Real rate = s[m] / c_;  // the mode's source (K/s)
      out[m] = lambda > 1e-12 * k_ / c_
                   ? std::exp(-lambda * t) * a[m] + rate / lambda * -std::expm1(-lambda * t)
                   : a[m] + rate * t;  // the constant mode
    }
    return Q * out;
  }

  long evaluations = 0;

 private:
  void conduct(const Real* T, Real* g) const {
    for (int i = 0; i < n_; ++i) {
      Real q = 0.0;
      if (i > 0) q += k_ * (T[i - 1] - T[i]);
      if (i < n_ - 1) q += k_ * (T[i + 1] - T[i]);
      g[i] = q / c_;
    }
  }
  int n_;
  bool autonomous_;
  std::vector<Real> b_;
  Real k_ = 2.0, c_ = 1.0e-2;  // W/K, J/K: explicit limit 2.5 ms
};

// Requirement: with an autonomous right-hand side, arkode-dirk (Jacobi and pairwise-Cholesky
// preconditioners) and arkode-imex answer repeated states from the memo: the temperatures are
// bit for bit those of the same integrator evaluating every request, the evaluations it
// saves are the ones it reports as reused, and it does save some (the SDIRK predictor asks
// for the step's start at every stage). A new window is a new problem: a steady window (a
// uniform body, no source: one state throughout) followed by one with a source from that
// same state must not be answered with the old g = 0 (the memo is cleared per window), as
// in a coupled run whose first windows bring no heat.
// References: the same runs without memo; the analytic solution of the linear ODE (eigen
// decomposition) to 1e-5 of the temperature range, which rtol 1e-8 over windows of 400
// explicit limits easily meets.
TEST(ThermalIntegrators, MemoAnswersWhatEvaluationGivesWithFewerEvaluations) {
  for (const char* type : {"{type: arkode-dirk, rtol: 1e-8, order: 3}",
                           "{type: arkode-dirk, rtol: 1e-8, preconditioner: pairwise-cholesky}",
                           "{type: arkode-imex, rtol: 1e-8}"}) {
    const int n = 40;
    std::vector<Real> answer[2];
    long evaluations[2], requests[2], reused[2];
    for (int memoised = 0; memoised < 2; ++memoised) {
      ChainRhs rhs(n, memoised == 1);
      auto integrator = ThermalIntegratorRegistry::instance().create(yaml(type));
      std::vector<Real> T(n);
      for (int i = 0; i < n; ++i) T[i] = i < n / 2 ? 400.0 : 300.0;  // a step: stiff start
      const Real window = 1.0;                                        // s
      for (int w = 0; w < 3; ++w) integrator->advance(rhs, w * window, window, T);
      Eigen::VectorXd T0(n);
      for (int i = 0; i < n; ++i) T0[i] = i < n / 2 ? 400.0 : 300.0;
      if (memoised) {
        const Eigen::VectorXd exact = rhs.exact(T0, 3.0 * window);
        for (int i = 0; i < n; ++i) EXPECT_NEAR(T[i], exact[i], 1e-5 * 100.0) << type << i;
      }
      // Then a uniform body without source (steady: every state of the window is the same
      // bits), and the next window turns the source on from that same state.
      std::fill(T.begin(), T.end(), 350.0);
      rhs.setSource(0.0);
      integrator->advance(rhs, 3.0 * window, window, T);
      for (int i = 0; i < n; ++i) ASSERT_EQ(T[i], 350.0) << type << i;
      rhs.setSource(2.0);
      integrator->advance(rhs, 4.0 * window, window, T);
      if (memoised) {
        const Eigen::VectorXd exact = rhs.exact(Eigen::VectorXd::Constant(n, 350.0), window);
        for (int i = 0; i < n; ++i) EXPECT_NEAR(T[i], exact[i], 1e-5 * 100.0) << type << i;
      }
      answer[memoised] = T;
      evaluations[memoised] = rhs.evaluations;
      requests[memoised] = integrator->stats().rhsEvaluations;
      reused[memoised] = integrator->stats().rhsReused;
    }
    for (int i = 0; i < n; ++i) EXPECT_EQ(answer[0][i], answer[1][i]) << type << " node " << i;
    EXPECT_EQ(reused[0], 0) << type;
    EXPECT_EQ(requests[0], requests[1]) << type;  // the same steps and stages
    EXPECT_EQ(evaluations[0], requests[0]) << type;
    EXPECT_EQ(evaluations[1], requests[1] - reused[1]) << type;
    EXPECT_GT(reused[1], requests[1] / 5) << type;
    std::printf("%s: %ld requests, %ld reused\n", type, requests[1], reused[1]);
  }
}

// A chain whose truncated operator (for the truncated preconditioners) is negative definite
// once gamma makes it count: its factorisation fails, as a truncated matrix can where the
// real operator is far from its one-ring part.
class IndefiniteTruncationChain : public ChainRhs {
 public:
  using ChainRhs::ChainRhs;
  void truncatedOperator(Real t, const Real*, Eigen::SparseMatrix<Real>& A2) override {
    lastTruncatedCall = t;
    A2 = (-matrix() - 50.0 * Eigen::MatrixXd::Identity(static_cast<int>(size()),
                                                        static_cast<int>(size())))
             .sparseView();
  }
  bool offersTruncatedOperator() const override { return true; }
  Real lastTruncatedCall = -1.0;  // the time of the last call (s), -1: none
};

// Requirement: a truncated preconditioner whose matrix is not positive definite does not stop
// the run: arkode-dirk goes on with the pairwise matrix (always positive definite), gives the
// same answer, and says when it fell back in its summary. Reference: the analytic solution
// of the linear ODE (eigen decomposition), to 1e-5 of the range as in the memo test; the
// pairwise run's temperatures within the tolerance's reach (1e-5 of the range).
TEST(ThermalIntegrators, TruncatedPreconditionerFallsBackToPairwiseWhenIndefinite) {
  const int n = 40;
  std::vector<Real> answer[2];
  for (const char* preconditioner : {"pairwise-cholesky", "truncated-cholesky"}) {
    IndefiniteTruncationChain rhs(n, true);
    auto integrator = ThermalIntegratorRegistry::instance().create(
        yaml(std::string("{type: arkode-dirk, rtol: 1e-8, preconditioner: ") + preconditioner +
             "}"));
    std::vector<Real> T(n);
    Eigen::VectorXd T0(n);
    for (int i = 0; i < n; ++i) T[i] = T0[i] = i < n / 2 ? 400.0 : 300.0;
    for (int w = 0; w < 3; ++w) integrator->advance(rhs, w * 1.0, 1.0, T);
    const Eigen::VectorXd exact = rhs.exact(T0, 3.0);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(T[i], exact[i], 1e-5 * 100.0) << preconditioner << i;
    const nlohmann::json s = integrator->summary();
    const bool truncated = std::string(preconditioner) == "truncated-cholesky";
    EXPECT_EQ(s.contains("preconditioner_fell_back_at_s"), truncated) << s.dump();
    // The pairwise matrix serves from the fallback on: no truncated matrix after it.
    if (truncated) {
      EXPECT_GE(rhs.lastTruncatedCall, 0.0);
      EXPECT_LE(rhs.lastTruncatedCall, s["preconditioner_fell_back_at_s"].get<Real>());
    } else {
      EXPECT_EQ(rhs.lastTruncatedCall, -1.0);
    }
    answer[truncated] = T;
  }
  for (int i = 0; i < n; ++i) EXPECT_NEAR(answer[1][i], answer[0][i], 1e-5 * 100.0) << i;
}

}  // namespace
}  // namespace tlsph

#include "hooke/solvers/trust_region.hpp"

#include "hooke/problem/step_problem.hpp"
#include "hooke/solvers/convergence_tests.hpp"

#include <Kokkos_Timer.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hooke {

namespace {
constexpr int kMaxKrylov = 1000;        // CG iterations per trust-region iteration
constexpr double kLinearFloor = 1e-10;  // the tightest relative CG residual asked for
constexpr double kAccept = 1e-4;        // the smallest actual / predicted decrease taken
}  // namespace

TrustRegionSolver::TrustRegionSolver(const StepProblem& problem,
                                     Teuchos::RCP<NewtonMatrix> jacobian, double rtol, double utol,
                                     double length, int maxIterations)
    : problem_(problem),
      jacobian_(std::move(jacobian)),
      rtol_(rtol),
      utol_(utol),
      length_(length),
      maxIterations_(maxIterations) {}

NewtonReport TrustRegionSolver::solve(Vector& x) const {
  NewtonReport report;
  Kokkos::Timer timer;
  const auto& map = problem_.dofMap();
  Vector r(map), w(map), inverse(map), s(map), p(map), q(map), res(map), z(map), trial(map),
      rTrial(map), ws(map), wp(map);
  problem_.enforcePins(x);
  jacobian_->assemble(x, &r);
  double energy = problem_.incrementalPotential(x);
  const double r0 = r.norm2();
  report.residualNorms.push_back(r0);
  double radius = -1;
  int watchdogSteps = 0;
  for (int k = 0;; ++k) {
    report.convergenceRatio = problem_.convergenceRatio(x, r, rtol_);
    if (report.convergenceRatio <= 1) {
      report.converged = true;
      break;
    }
    if (k == maxIterations_) {
      report.failure = "no convergence in " + std::to_string(maxIterations_) +
                       " iterations (Nonlinear Solver/Trust-Region Iterations)";
      break;
    }
    jacobian_->absoluteRowSums(w);
    inverse.reciprocal(w);
    const double rNorm = r.norm2();
    // The first region holds the preconditioned gradient step; later ones follow the model's
    // agreement with E.
    z.elementWiseMultiply(1.0, inverse, r, 0.0);
    if (radius < 0) radius = std::sqrt(r.dot(z));
    // Steihaug-Toint CG on J s = -r: from s = 0, each iterate lowers the model; it stops at the
    // boundary along negative curvature or a step too long, else at its inexact-Newton
    // tolerance.
    const double eta = std::max(kLinearFloor, std::min(0.1, rNorm / r0));
    s.putScalar(0.0);
    res.update(-1.0, r, 0.0);
    z.scale(-1.0);
    Tpetra::deep_copy(p, z);
    double rz = res.dot(z);
    bool boundary = false, solved = false;
    int iterations = 0;
    while (iterations < kMaxKrylov) {
      ++iterations;
      jacobian_->apply(p, q);
      const double curvature = p.dot(q);
      ws.elementWiseMultiply(1.0, w, s, 0.0);
      wp.elementWiseMultiply(1.0, w, p, 0.0);
      const double sws = s.dot(ws), swp = s.dot(wp), pwp = p.dot(wp);
      const double alpha = curvature > 0 ? rz / curvature : 0;
      if (!(curvature > 0) || sws + alpha * (2 * swp + alpha * pwp) >= radius * radius) {
        // tau >= 0 with ||s + tau p||_W = radius
        const double tau =
            (-swp + std::sqrt(std::max(0.0, swp * swp + pwp * (radius * radius - sws)))) / pwp;
        s.update(tau, p, 1.0);
        boundary = true;
        break;
      }
      s.update(alpha, p, 1.0);
      res.update(-alpha, q, 1.0);
      if (res.norm2() <= eta * rNorm) {
        solved = true;
        break;
      }
      z.elementWiseMultiply(1.0, inverse, res, 0.0);
      const double next = res.dot(z);
      p.update(1.0, z, next / rz);
      rz = next;
    }
    report.linearIterations.push_back(iterations);
    problem_.zeroPinned(s);
    jacobian_->apply(s, q);
    const double predicted = -(r.dot(s) + 0.5 * s.dot(q));
    trial.update(1.0, x, 1.0, s, 0.0);
    problem_.evaluate(trial, &rTrial, nullptr);
    const double trialEnergy = problem_.incrementalPotential(trial);
    const double actual = energy - trialEnergy, trialNorm = rTrial.norm2();
    ws.elementWiseMultiply(1.0, w, s, 0.0);
    const double length = std::sqrt(s.dot(ws));
    // Where E's change is below its round-off, the residual decides, as in the line search:
    // a step that lowers it, or, a few times a solve, one that does not double it (where stiff
    // nodes hold ||r|| at their round-off while others are still far from the root).
    const bool roundoff =
        std::abs(actual) <= 1e-12 * (std::abs(energy) + std::abs(trialEnergy)) || !(predicted > 0);
    const bool watched =
        roundoff && !(trialNorm < rNorm) && roundoffWatchdog(trialNorm, rNorm, watchdogSteps);
    const double rho = roundoff ? (trialNorm < rNorm || watched ? 1.0 : 0.0) : actual / predicted;
    const bool finite = std::isfinite(trialEnergy) && std::isfinite(trialNorm);
    if (!finite || (!roundoff && rho < 0.25))
      radius = 0.25 * length;
    else if (roundoff && rho < 0.25)
      radius *= 2;  // E cannot judge s: the whole Newton correction, which the update test can
    else if (rho > 0.75 && boundary)
      radius *= 2;
    // Where the residual is at its round-off E says nothing: as in Newton's update test, a
    // tightly solved Newton correction inside the region that moves no node by more than the
    // tolerance ends the solve (at coordinates of 100, near_coincident's trust region reached
    // |r| 7e-16 and shrank to round-off without passing the residual test).
    if (utol_ > 0 && finite && solved && eta <= kLinearFloor && trialNorm < r0 &&
        movedWithin(trial, x, 1.0, utol_ * length_)) {
      Tpetra::deep_copy(x, trial);
      Tpetra::deep_copy(r, rTrial);
      report.residualNorms.push_back(trialNorm);
      report.convergenceRatio = problem_.convergenceRatio(x, r, rtol_);
      report.converged = true;
      break;
    }
    if (finite && rho > kAccept) {
      Tpetra::deep_copy(x, trial);
      Tpetra::deep_copy(r, rTrial);
      energy = trialEnergy;
      jacobian_->assemble(x, nullptr);
    }
    report.residualNorms.push_back(r.norm2());
    ws.elementWiseMultiply(1.0, w, x, 0.0);
    if (!(radius > std::numeric_limits<double>::epsilon() * std::sqrt(x.dot(ws)))) {
      report.convergenceRatio = problem_.convergenceRatio(x, r, rtol_);
      report.converged = report.convergenceRatio <= 1;
      if (!report.converged)
        report.failure = "the trust region shrank to the round-off of the positions";
      break;
    }
  }
  report.totalSeconds = timer.seconds();
  return report;
}

}  // namespace hooke

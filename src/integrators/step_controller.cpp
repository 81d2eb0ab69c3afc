#include "hooke/integrators/step_controller.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hooke {

namespace {
Teuchos::RCP<Teuchos::EnhancedNumberValidator<double>> range(double lo, double hi) {
  auto v = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
  v->setMin(lo);
  v->setMax(hi);
  return v;
}
}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> validAdaptiveParameters() {
  constexpr double tiny = std::numeric_limits<double>::min();
  constexpr double huge = std::numeric_limits<double>::max();
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Adaptive"));
  valid->set("Tolerance", 1e-4,
             "Largest accepted estimate of a step's local error: the largest displacement error "
             "of any node, relative to the network's size (its bounding-box diagonal). Keep it "
             "well above the Newton tolerances, which bound how well the estimate is known",
             range(tiny, 1.0));
  valid->set("Safety Factor", 0.9,
             "dt_new = dt * safety * (Tolerance / error)^(1 / (order + 1)); below 1 so that the "
             "next step is likely accepted",
             range(0.1, 1.0));
  valid->set("Growth Limit", 2.0,
             "Largest factor by which one step may exceed the last (BDF2 stays second order up "
             "to 2.4)",
             range(1.0, 10.0));
  valid->set(
      "Shrink Limit", 0.2,
      "Smallest factor by which a step rejected for its error is cut in one go (a step whose "
      "Newton solve fails, from both initial guesses, is halved)",
      range(0.01, 0.9));
  valid->set("Minimum Time Step", 0.0,
             "A step that must be smaller than this to meet the tolerance stops the run with an "
             "error; 0: Time Step * 1e-6",
             range(0.0, huge));
  valid->set("Maximum Time Step", 0.0, "Largest step taken; 0: no limit but the output times",
             range(0.0, huge));
  return valid;
}

StepController::StepController(const Teuchos::ParameterList& params, double dt)
    : tolerance_(params.get<double>("Tolerance")),
      safety_(params.get<double>("Safety Factor")),
      growth_(params.get<double>("Growth Limit")),
      shrink_(params.get<double>("Shrink Limit")),
      minimumStep_(params.get<double>("Minimum Time Step") > 0
                       ? params.get<double>("Minimum Time Step")
                       : 1e-6 * dt),
      maximumStep_(params.get<double>("Maximum Time Step") > 0
                       ? params.get<double>("Maximum Time Step")
                       : std::numeric_limits<double>::infinity()),
      proposed_(std::min(dt, maximumStep_)) {}

double StepController::clamp(double dt) const { return std::min(dt, maximumStep_); }

bool StepController::judge(double dt, double error, int order) {
  const double ideal =
      error > 0 ? safety_ * std::pow(tolerance_ / error, 1.0 / (order + 1)) : growth_;
  const bool accepted = error <= tolerance_;
  // A rejected step must shrink by a real amount, even when the estimate only just missed.
  const double factor =
      accepted ? std::clamp(ideal, shrink_, growth_) : std::clamp(ideal, shrink_, 0.9);
  proposed_ = clamp(dt * factor);
  return accepted;
}

void StepController::solveFailed(double dt) { proposed_ = clamp(0.5 * dt); }

}  // namespace hooke

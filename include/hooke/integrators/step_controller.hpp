#pragma once
// Adaptive time steps (`Time Integration/Adaptive`): accepts a step when its estimated local
// error is within the tolerance and proposes the next step size from it, the classic
// dt_new = dt * safety * (tolerance / error)^(1 / (p + 1)) within growth and shrink limits.
// The error is the largest estimated local displacement error of any node, relative to the
// network's size; it knows nothing else of the network or the integrator.

#include <Teuchos_ParameterList.hpp>

namespace hooke {

/// The `Time Integration/Adaptive` sublist: every key with its default, validator and
/// documentation. Adaptive stepping is on when a scene names the sublist.
Teuchos::RCP<const Teuchos::ParameterList> validAdaptiveParameters();

class StepController {
 public:
  /// `params`: the validated Adaptive sublist; `dt`: the scene's Time Step, the first step.
  StepController(const Teuchos::ParameterList& params, double dt);

  double tolerance() const { return tolerance_; }
  double minimumStep() const { return minimumStep_; }
  /// The size for the next step to try, before it is cut to land on an output time.
  double proposed() const { return proposed_; }
  void setProposed(double dt) { proposed_ = dt; }

  /// After a solved step of size dt with relative error `error` and order p: true if it is
  /// accepted. Either way, proposed() becomes the size to go on with (the retry on rejection).
  bool judge(double dt, double error, int order);
  /// After a step of size dt whose Newton solve failed: proposed() becomes dt / 2.
  void solveFailed(double dt);

 private:
  double clamp(double dt) const;

  double tolerance_, safety_, growth_, shrink_, minimumStep_, maximumStep_;
  double proposed_;
};

}  // namespace hooke

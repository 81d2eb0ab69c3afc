#include "hooke/integrators/integrator.hpp"

#include "hooke/integrators/backward_euler.hpp"
#include "hooke/integrators/bdf2.hpp"
#include "hooke/integrators/step_controller.hpp"
#include "hooke/integrators/velocity_verlet.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <limits>
#include <stdexcept>

namespace hooke {

Teuchos::RCP<const Teuchos::ParameterList> validTimeIntegrationParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Time Integration"));
  Teuchos::setStringToIntegralParameter<int>(
      "Method", "Backward Euler",
      "Time integrator: Backward Euler (implicit, first order, strongly dissipative), BDF2 "
      "(implicit, second order; its first step is backward Euler) or Velocity Verlet "
      "(explicit, symplectic, second order, first order in velocity-dependent forces such as "
      "Dashpots; fixed steps below its stability limit, which it estimates from the initial "
      "state, a Ground's stiffness included, and refuses a Time Step above; a step that the "
      "network has stiffened beyond it is halved; docs/accuracy.md says from which dt implicit "
      "steps pay)",
      Teuchos::tuple<std::string>("Backward Euler", "BDF2", "Velocity Verlet"), valid.get());
  const auto positive = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
  positive->setMin(std::numeric_limits<double>::min());
  valid->set("Time Step", 1e-2,
             "Time step dt (> 0); with Adaptive, the first step and the unit of the output "
             "times",
             positive);
  const auto count = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>());
  count->setMin(0);
  valid->set("Number of Steps", 10,
             "Steps to take (>= 0), counted from step 0, also after a restart; with Adaptive, "
             "the run ends at Number of Steps * Time Step whatever steps that takes",
             count);
  const auto nonNegative = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
  nonNegative->setMin(0.0);
  valid->set("End Time", 0.0,
             "Simulated time at which the run ends, instead of Number of Steps (give one of "
             "the two); with fixed steps a whole number of Time Steps. 0: Number of Steps * "
             "Time Step. Counted from t = 0, also after a restart",
             nonNegative);
  valid->set("Maximum Step Halvings", 6,
             "A step whose Newton solve fails (after trying the other Initial Guess) is redone "
             "as two half steps, recursively, at most this many times; then the run stops "
             "with an error (0: no sub-stepping). Not used with Adaptive, whose controller "
             "shrinks the step instead",
             count);
  valid
      ->sublist("Adaptive", false,
                "Adaptive time steps with local error control; on when the scene names this "
                "sublist. Frames land at multiples of VTK Every * Time Step, and the run ends "
                "at Number of Steps * Time Step")
      .setParameters(*validAdaptiveParameters());
  return valid;
}

std::unique_ptr<Integrator> makeIntegrator(const Teuchos::ParameterList& params,
                                           const Teuchos::RCP<StepProblem>& problem) {
  const auto method = params.get<std::string>("Method");
  if (method == "Backward Euler") return std::make_unique<BackwardEuler>();
  if (method == "BDF2") return std::make_unique<Bdf2>(problem->dofMap());
  if (method == "Velocity Verlet") return std::make_unique<VelocityVerlet>(problem);
  throw std::logic_error("hooke: the validator let through an unknown method '" + method + "'");
}

}  // namespace hooke

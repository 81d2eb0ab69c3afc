#include "hooke/integrators/velocity_verlet.hpp"

#include "hooke/core/error.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <cmath>
#include <limits>
#include <sstream>

namespace hooke {

namespace {

/// The least mass of a node with a free dof, over all ranks.
double lightestFreeMass(const ScalarView& masses, const Vector& free) {
  const auto M = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), masses);
  const auto keep = free.getLocalViewHost(Tpetra::Access::ReadOnly);
  double lightest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < keep.extent(0); ++i)
    if (keep(i, 0) != 0) lightest = std::min(lightest, M(i / kDim));
  double global = 0;
  Teuchos::reduceAll(*free.getMap()->getComm(), Teuchos::REDUCE_MIN, lightest,
                     Teuchos::outArg(global));
  return global;
}

}  // namespace

VelocityVerlet::VelocityVerlet(Teuchos::RCP<StepProblem> problem)
    : problem_(std::move(problem)),
      acceleration_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      next_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      reference_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      force_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      origin_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      scratch_(Teuchos::rcp(new Vector(problem_->dofMap()))) {}

void VelocityVerlet::accelerate(const Vector& x, const Vector& origin, double time,
                                Vector& acceleration) {
  problem_->setStep(x, origin, {0.0, 1.0, time});
  problem_->force(x, *force_);
  const auto f =
      Kokkos::subview(force_->getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0);
  const auto a = Kokkos::subview(acceleration.getLocalViewDevice(Tpetra::Access::OverwriteAll),
                                 Kokkos::ALL(), 0);
  const auto M = problem_->masses();
  Kokkos::parallel_for(
      "hooke::VelocityVerlet::accelerate", Kokkos::RangePolicy<ExecutionSpace>(0, a.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i) { a(i) = f(i) / M(i / kDim); });
  problem_->zeroPinned(acceleration);
}

StepData VelocityVerlet::predict(const State& state, double dt, Vector& predictor,
                                 Vector& velocityOrigin) {
  if (!known_) {
    scratch_->update(1.0, *state.positions, -1.0, *state.velocities, 0.0);  // U = U^n
    problem_->enforcePins(*scratch_);  // pins do not move, whatever velocity they were given
    accelerate(*state.positions, *scratch_, state.time, *acceleration_);
    known_ = true;
  }
  predictor.update(1.0, *state.positions, dt, *state.velocities, 0.0);
  predictor.update(0.5 * dt * dt, *acceleration_, 1.0);
  // At the new positions, velocity-dependent forces see U^(n+1/2) = U^n + dt/2 a^n.
  velocityOrigin.update(1.0, predictor, -1.0, *state.velocities, 0.0);
  velocityOrigin.update(-0.5 * dt, *acceleration_, 1.0);
  problem_->enforcePins(velocityOrigin);
  Tpetra::deep_copy(*origin_, velocityOrigin);
  return {0.0, 1.0, state.time + dt};
}

double VelocityVerlet::frequencySquared(const Vector& a1, const Vector& a0, const Vector& x1,
                                        const Vector& x0) const {
  const auto view = [](const Vector& v) {
    return Kokkos::subview(v.getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0);
  };
  const auto A1 = view(a1), A0 = view(a0), X1 = view(x1), X0 = view(x0);
  const auto M = problem_->masses();
  double local[2] = {0, 0}, global[2] = {0, 0};  // |da|_M^2, |dx|_M^2
  Kokkos::parallel_reduce(
      "hooke::VelocityVerlet::accelerationChange",
      Kokkos::RangePolicy<ExecutionSpace>(0, A0.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i, double& sum) {
        const double d = A1(i) - A0(i);
        sum += M(i / kDim) * d * d;
      },
      local[0]);
  Kokkos::parallel_reduce(
      "hooke::VelocityVerlet::positionChange", Kokkos::RangePolicy<ExecutionSpace>(0, X0.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i, double& sum) {
        const double d = X1(i) - X0(i);
        sum += M(i / kDim) * d * d;
      },
      local[1]);
  Teuchos::reduceAll(*problem_->dofMap()->getComm(), Teuchos::REDUCE_SUM, 2, local, global);
  return global[1] > 0 ? std::sqrt(global[0] / global[1]) : 0.0;
}

std::string VelocityVerlet::checkStep(const State& state, const Vector& solved, double dt) {
  accelerate(solved, *origin_, state.time + dt, *next_);
  // Where a link collapsed or its ends passed each other, the tangent can outgrow the start's
  // bound within one step, too fast for the secant below to see.
  switch (problem_->stiffening(*state.positions, solved)) {
    case Stiffening::Unresolved:
      return name() +
             ": the ends of a link met or passed each other within one step (it turned by a "
             "right angle or more); its force flips there, which no explicit step follows: take "
             "an implicit Method (or a smaller Time Step, where the step and not the motion "
             "made the ends pass)";
    case Stiffening::Possible:
      if (const double here = limitAt(solved, *origin_, state.time + dt); dt > here)
        return name() + ": a link compressed below half its rest length is stiffer than at the " +
               "start: the stability limit at the new positions is " + messageNumber(here) +
               ", below the Time Step " + messageNumber(dt) +
               "; take a smaller Time Step, or an implicit Method";
      break;
    case Stiffening::None:
      break;
  }
  const double limit = 4 / (dt * dt);
  if (!(frequencySquared(*next_, *acceleration_, solved, *state.positions) > limit)) return "";
  // The change may be the clock's (a load that switched on) and not the positions': the same
  // forces at the old positions, at the new time and velocities, tell them apart.
  scratch_->update(1.0, *origin_, 1.0, *state.positions, 0.0);  // old X minus the new U
  scratch_->update(-1.0, solved, 1.0);
  accelerate(*state.positions, *scratch_, state.time + dt, *reference_);
  const double q = frequencySquared(*next_, *reference_, solved, *state.positions);
  if (!(q > limit)) return "";
  std::ostringstream why;
  why << name() << ": the network has stiffened since the start (a contact, or links far from "
      << "their rest length): a mode with w dt = " << std::sqrt(q) * dt
      << " grows, where w dt must stay below 2; take a smaller Time Step, or an implicit Method";
  return why.str();
}

void VelocityVerlet::advance(State& state, const Vector& solved, double dt) {
  state.velocities->update(0.5 * dt, *acceleration_, 1.0);
  // A copy, not a swap: the simulation keeps (and restores, when a step fails) the vectors
  // history() gave it.
  Tpetra::deep_copy(*acceleration_, *next_);
  state.velocities->update(0.5 * dt, *acceleration_, 1.0);
  Tpetra::deep_copy(*state.positions, solved);
  state.time += dt;
}

int VelocityVerlet::localError(const State&, const Vector&, double, Vector& error) const {
  error.putScalar(0.0);
  return 2;
}

double VelocityVerlet::stabilityLimit(const State& state) const {
  Vector origin(problem_->dofMap());
  origin.update(1.0, *state.positions, -1.0, *state.velocities, 0.0);
  problem_->enforcePins(origin);
  return limitAt(*state.positions, origin, state.time);
}

double VelocityVerlet::limitAt(const Vector& x, const Vector& origin, double time) const {
  // K at c = 0; K + C at c = 1 (U = c (X - Y) = U^n with Y = X - U^n), C their difference;
  // both without the masses, which would swamp a soft K in round-off.
  Vector free(problem_->dofMap());
  free.putScalar(1.0);
  problem_->zeroPinned(free);
  if (stiffness_.is_null()) {
    stiffness_ = problem_->createMatrix();
    damping_ = problem_->createMatrix();
  }
  const auto& K = stiffness_;
  problem_->setStep(x, origin, {1.0, 0.0, time});
  problem_->tangent(x, *K);
  // A contact adds at most its stiffness over the node's mass to the largest eigenvalue (Weyl).
  double contact = 0;
  for (const auto& effect : problem_->effects()) contact += effect->contactStiffness();
  const double w2 = problem_->frequencyBound(*K) +
                    (contact > 0 ? contact / lightestFreeMass(problem_->masses(), free) : 0.0);
  // Both matrices share one graph and layout: C is the difference of their values.
  const auto& C = damping_;
  problem_->setStep(x, origin, {1.0, 1.0, time});
  problem_->tangent(x, *C);
  C->resumeFill();
  const auto c = C->getLocalMatrixDevice().values;
  const auto k = K->getLocalMatrixDevice().values;
  Kokkos::parallel_for(
      "hooke::VelocityVerlet::damping", Kokkos::RangePolicy<ExecutionSpace>(0, c.extent(0)),
      KOKKOS_LAMBDA(const size_t e) { c(e) -= k(e); });
  C->fillComplete();
  const double g = problem_->frequencyBound(*C);
  if (w2 <= 0) return g > 0 ? 2 / g : std::numeric_limits<double>::infinity();
  const double w = std::sqrt(w2), z = g / (2 * w);
  return 2 / w * (std::sqrt(1 + z * z) - z);
}

}  // namespace hooke

#include "hooke/integrators/velocity_verlet.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Vector.hpp>

#include <cmath>
#include <limits>

namespace hooke {

namespace {

/// The largest, over the free rows of A - D (D: the mass diagonal, in `masses` per node), of
/// each row's absolute sum over its node's mass: Gershgorin's bound on the eigenvalues of
/// M^-1 (A - D). A pinned row is M I alone and gives 0.
double gershgorinBound(const CrsMatrix& A, const ScalarView& masses, bool subtractMass) {
  const auto M = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), masses);
  const auto local = A.getLocalMatrixHost();
  const auto& rows = *A.getRowMap();
  const auto& columns = *A.getColMap();
  double largest = 0;
  for (LocalOrdinal i = 0; i < static_cast<LocalOrdinal>(local.numRows()); ++i) {
    const LocalOrdinal node = i / kDim;
    const GlobalOrdinal self = rows.getGlobalElement(i);
    double sum = 0;
    for (auto e = local.graph.row_map(i); e < local.graph.row_map(i + 1); ++e) {
      double v = local.values(e);
      if (subtractMass && columns.getGlobalElement(local.graph.entries(e)) == self) v -= M(node);
      sum += std::abs(v);
    }
    largest = std::max(largest, sum / M(node));
  }
  double global = 0;
  Teuchos::reduceAll(*rows.getComm(), Teuchos::REDUCE_MAX, largest, Teuchos::outArg(global));
  return global;
}

}  // namespace

VelocityVerlet::VelocityVerlet(Teuchos::RCP<StepProblem> problem)
    : problem_(std::move(problem)),
      acceleration_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      force_(Teuchos::rcp(new Vector(problem_->dofMap()))),
      origin_(Teuchos::rcp(new Vector(problem_->dofMap()))) {}

void VelocityVerlet::accelerate(const Vector& x, double time) {
  problem_->setStep(x, *origin_, {0.0, 1.0, time});
  problem_->force(x, *force_);
  const auto f =
      Kokkos::subview(force_->getLocalViewDevice(Tpetra::Access::ReadOnly), Kokkos::ALL(), 0);
  const auto a = Kokkos::subview(acceleration_->getLocalViewDevice(Tpetra::Access::OverwriteAll),
                                 Kokkos::ALL(), 0);
  const auto M = problem_->masses();
  Kokkos::parallel_for(
      "hooke::VelocityVerlet::accelerate", Kokkos::RangePolicy<ExecutionSpace>(0, a.extent(0)),
      KOKKOS_LAMBDA(const LocalOrdinal i) { a(i) = f(i) / M(i / kDim); });
  problem_->zeroPinned(*acceleration_);
}

StepData VelocityVerlet::predict(const State& state, double dt, Vector& predictor,
                                 Vector& velocityOrigin) {
  if (!known_) {
    origin_->update(1.0, *state.positions, -1.0, *state.velocities, 0.0);  // U = U^n
    problem_->enforcePins(*origin_);  // pins do not move, whatever velocity they were given
    accelerate(*state.positions, state.time);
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

void VelocityVerlet::advance(State& state, const Vector& solved, double dt) {
  state.velocities->update(0.5 * dt, *acceleration_, 1.0);
  accelerate(solved, state.time + dt);
  state.velocities->update(0.5 * dt, *acceleration_, 1.0);
  Tpetra::deep_copy(*state.positions, solved);
  state.time += dt;
}

int VelocityVerlet::localError(const State&, const Vector&, double, Vector& error) const {
  error.putScalar(0.0);
  return 2;
}

double VelocityVerlet::stabilityLimit(const State& state) const {
  // K and C from the Newton matrix J = M + h^2 (K + c C) at h^2 = 1: at c = 0, J - M = K; the
  // difference of c = 1 and c = 0 is C. Velocities U^n: U = c (X - Y) with Y = X - U^n.
  const auto J = problem_->createMatrix();
  Vector origin(problem_->dofMap());
  origin.update(1.0, *state.positions, -1.0, *state.velocities, 0.0);
  problem_->enforcePins(origin);
  problem_->setStep(*state.positions, origin, {1.0, 0.0, state.time});
  problem_->evaluate(*state.positions, nullptr, J.get());
  const double w2 = gershgorinBound(*J, problem_->masses(), true);
  // At c = 1, J = M + K + C: C is the difference (both matrices share one graph and layout).
  const auto C = problem_->createMatrix();
  problem_->setStep(*state.positions, origin, {1.0, 1.0, state.time});
  problem_->evaluate(*state.positions, nullptr, C.get());
  C->resumeFill();
  const auto c = C->getLocalMatrixDevice().values;
  const auto k = J->getLocalMatrixDevice().values;
  Kokkos::parallel_for(
      "hooke::VelocityVerlet::damping", Kokkos::RangePolicy<ExecutionSpace>(0, c.extent(0)),
      KOKKOS_LAMBDA(const size_t e) { c(e) -= k(e); });
  C->fillComplete();
  const double g = gershgorinBound(*C, problem_->masses(), false);
  if (w2 <= 0) return g > 0 ? 2 / g : std::numeric_limits<double>::infinity();
  const double w = std::sqrt(w2), z = g / (2 * w);
  return 2 / w * (std::sqrt(1 + z * z) - z);
}

}  // namespace hooke

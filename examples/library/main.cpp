// Hooke as a library: build a network in code -- a chain of ten masses hanging from a pinned
// end -- step it, and print where its free end is. Build it against an installed Hooke:
//   cmake -S examples/library -B build-library -DCMAKE_PREFIX_PATH=<prefix> && cmake --build
//   build-library
#include <hooke/scene/scene.hpp>
#include <hooke/simulation/simulation.hpp>

#include <Teuchos_DefaultComm.hpp>
#include <Tpetra_Core.hpp>

#include <iostream>

int main(int argc, char* argv[]) {
  Tpetra::ScopeGuard tpetra(&argc, &argv);
  hooke::Network chain;
  for (int k = 0; k < 10; ++k) {
    chain.positions.insert(chain.positions.end(), {0.1 * k, 0.0, 0.0});
    chain.velocities.insert(chain.velocities.end(), {0.0, 0.0, 0.0});
    chain.masses.push_back(0.01);
    if (k == 0) continue;
    chain.linkNodes.insert(chain.linkNodes.end(), {k - 1, k});
    chain.stiffness.push_back(500.0);
    chain.restLength.push_back(0.1);
  }
  auto params = Teuchos::rcp(new Teuchos::ParameterList);
  auto& effects = params->sublist("Scene").sublist("Effects");
  effects.sublist("Gravity");
  effects.sublist("Pinned Nodes").set("Nodes", Teuchos::Array<int>(1, 0));  // node 0
  params->sublist("Time Integration").set("Time Step", 0.005).set("Number of Steps", 200);
  params->sublist("Output").set("Directory", "library-output");

  const auto comm = Teuchos::DefaultComm<int>::getComm();
  const hooke::Scene scene = hooke::makeScene(chain, params);
  hooke::Simulation simulation(scene, comm);
  simulation.run();
  const auto end = simulation.state().positions->getLocalViewHost(Tpetra::Access::ReadOnly);
  if (comm->getSize() == 1) std::cout << "free end at z = " << end(3 * 9 + 2, 0) << " after 1 s\n";
  return 0;
}

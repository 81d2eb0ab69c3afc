#include "hooke/scene/scene_parameters.hpp"

#include "hooke/effects/registry.hpp"
#include "hooke/integrators/integrator.hpp"
#include "hooke/io/generators.hpp"
#include "hooke/network/partition.hpp"
#include "hooke/output/checkpoint.hpp"
#include "hooke/output/run_output.hpp"
#include "hooke/scene/structures.hpp"
#include "hooke/solvers/linear_solver.hpp"
#include "hooke/solvers/newton_solver.hpp"

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <limits>
#include <sstream>

namespace hooke {

namespace {

using Teuchos::ParameterList;

/// A sublist with documentation (ParameterList::set would drop the doc string of a list).
void setSublist(ParameterList& parent, const std::string& name, const ParameterList& list,
                const std::string& doc) {
  parent.sublist(name, false, doc).setParameters(list);
}

Teuchos::RCP<ParameterList> validSceneSublist() {
  auto valid = Teuchos::rcp(new ParameterList("Scene"));
  // Checks the type only: a missing file is reported by its reader, with its path.
  const auto fileName = Teuchos::rcp(new Teuchos::FileNameValidator(false));
  setStructureKeys(*valid, false);
  valid->set("Mass File", "",
             "Hooke's own mass file (first line N, then one mass a line; not IBAMR's .mass, which "
             "lists i mass kappa); replaces Node Mass when given",
             fileName);
  valid->set("Velocity File", "",
             "Initial velocities (count line, then vx vy vz a line); default: at rest", fileName);
  const auto positive = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
  positive->setMin(std::numeric_limits<double>::min());
  valid->set("Node Mass", 1.0, "Mass of every node (> 0) when no Mass File is given", positive);
  const auto dimension = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>(2, 3, 1));
  valid->set("Dimension", 3,
             "3, or 2 for a planar run, as IBAMR's 2-D runs: a third vertex column is ignored "
             "(z = 0) and every node's z is held at 0",
             dimension);
  // IBAMR's keys for every structure (IBStandardInitializer's input database).
  const auto number = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
  valid->set("Length Scale Factor", 1.0,
             "IBAMR's length_scale_factor (> 0): vertex positions and spring rest lengths are "
             "multiplied by it",
             positive);
  valid->set("Position Shift", Teuchos::Array<double>(3, 0.0),
             "IBAMR's posn_shift: added to every vertex position before the scaling (IBAMR: "
             "X = Length Scale Factor (X + Position Shift)), three components",
             Teuchos::rcp(new Teuchos::ArrayNumberValidator<double>(number)));
  ParameterList structure;
  setStructureKeys(structure, true);
  ParameterList structures;
  setSublist(structures, kStructureName, structure,
             "One structure, under a name of the scene's choosing, with its own files");
  setSublist(*valid, "Structures", structures,
             "Several structures, as IBAMR's structure_names lists them: one sublist each, in "
             "order, named as the scene likes, each with its own files (structure files number "
             "its own nodes, which follow the previous structure's). Scene's own Vertex, Spring, "
             "Cross Spring and Massive Points Files and Uniform keys are then not given");
  setSublist(*valid, "Effects", *EffectRegistry::builtIn().validParameters(),
             "The effects the scene simulates, one sublist each; an effect not named here is "
             "never built. Springs exist whenever there are links");
  setSublist(*valid, "Generator", *io::validGeneratorParameters(),
             "A built-in network instead of Vertex and Spring files");
  return valid;
}

}  // namespace

Teuchos::RCP<const ParameterList> validSceneParameters() {
  auto valid = Teuchos::rcp(new ParameterList("Hooke"));
  setSublist(*valid, "Scene", *validSceneSublist(),
             "The network: nodes, links, masses, velocities");
  setSublist(*valid, "Time Integration", *validTimeIntegrationParameters(), "Time stepping");
  setSublist(*valid, "Nonlinear Solver", *validNonlinearSolverParameters(),
             "Newton's method per step");
  setSublist(*valid, "Linear Solver", *validLinearSolverParameters(),
             "A Stratimikos list (validated by Stratimikos, Belos and Ifpack2 themselves); "
             "default: Belos Pseudo Block CG + Hooke's Block Gauss-Seidel, tolerance 1e-10 "
             "(xml-params/linear-solver/cg-block-sgs.xml)");
  setSublist(*valid, "Distribution", *validDistributionParameters(),
             "Which rank owns which node, and in which order each keeps its own");
  setSublist(*valid, "Output", *validOutputParameters(), "What is written, and where");
  setSublist(*valid, "Checkpoint", *validCheckpointParameters(),
             "Checkpoints to continue a run from (hooke scene.xml --restart FILE)");
  for (const auto& opaque : kOpaqueLists) {
    ParameterList* list = valid.get();
    std::stringstream parts(opaque);
    for (std::string part; std::getline(parts, part, '/');) list = &list->sublist(part, true);
    list->disableRecursiveValidation();
  }
  return valid;
}

Teuchos::RCP<const ParameterList> documentedSceneParameters() {
  auto valid = Teuchos::rcp(new ParameterList(*validSceneParameters()));
  const std::string doc = valid->getEntry("Linear Solver").docString();
  valid->remove("Linear Solver");
  valid->sublist("Linear Solver", false, doc).setParameters(*defaultLinearSolverParameters());
  return valid;
}

}  // namespace hooke

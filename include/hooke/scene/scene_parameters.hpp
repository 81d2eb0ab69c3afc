#pragma once
// The master parameter list: every key Hooke accepts, each module's list under its sublist, with
// the defaults, validators and documentation the modules give them.

#include <Teuchos_ParameterList.hpp>

#include <set>
#include <string>

namespace hooke {

/// Sublists handed to Trilinos as they are; Trilinos validates them itself.
inline const std::set<std::string> kOpaqueLists = {"Nonlinear Solver/NOX/", "Linear Solver/"};

/// Scene/Structures's one sublist in the valid list, which stands for each of the scene's.
inline constexpr const char* kStructureName = "(structure name)";

/// Every key Hooke accepts, with its default, validator and documentation.
Teuchos::RCP<const Teuchos::ParameterList> validSceneParameters();

/// The valid list as `hooke --print-valid-parameters` shows it: Hooke's own Linear Solver list
/// (CG + Block Gauss-Seidel) in place of Stratimikos's defaults (Amesos, GMRES), which are not
/// what Hooke runs with.
Teuchos::RCP<const Teuchos::ParameterList> documentedSceneParameters();

}  // namespace hooke

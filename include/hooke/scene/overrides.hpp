#pragma once
// `--set Sublist/Key=value`: keys of a scene given on the command line, read as strictly as the
// file's own values and typed by the key they replace.

#include "hooke/io/parameter_text.hpp"

#include <Teuchos_ParameterList.hpp>

#include <string>
#include <vector>

namespace hooke {

/// Applies each "Sublist/Key=value" of `specs` to `params`, in order; a value takes the type of
/// the key's value in `params`, else in `valid`. An override of End Time or Number of Steps
/// replaces the file's other one. `where` learns each key's origin, for later messages.
void applyOverrides(Teuchos::ParameterList& params, const Teuchos::ParameterList& valid,
                    const std::vector<std::string>& specs, io::KeyLocator& where);

}  // namespace hooke

#pragma once
// A scene's parameters checked against the valid list, the one path every scene (from a file, from
// code, from Python) goes through: keys known, types right, numbers finite, Teuchos's validators
// run, the structures checked one by one, every default filled in; each error in Hooke's words,
// naming the file, the line and the value.

#include "hooke/io/parameter_text.hpp"

#include <Teuchos_ParameterList.hpp>

#include <string>

namespace hooke {

/// Checks `params` against `valid` and fills in every default; throws InputError with `where`'s
/// file and line (`path` names a scene built in code).
void validateScene(Teuchos::ParameterList& params, const Teuchos::ParameterList& valid,
                   const std::string& path, const io::KeyLocator& where);

/// How a scene writes a value of `entry`'s type, for messages: in XML the type is named, in
/// YAML (`yaml`) it is read off the value.
std::string typeInWords(const Teuchos::ParameterEntry& entry, bool yaml = false);

}  // namespace hooke

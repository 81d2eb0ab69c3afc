#include "hooke/scene/overrides.hpp"

#include "hooke/core/error.hpp"
#include "hooke/scene/scene_parameters.hpp"
#include "hooke/scene/validation.hpp"

#include <cstdlib>
#include <sstream>
#include <utility>

namespace hooke {

namespace {

using io::numberProblem;
using io::trimmed;
using Teuchos::ParameterList;

void applyOverride(ParameterList& params, const ParameterList& valid, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + spec + "': expected 'Sublist/Key=value'");
  const std::string path = spec.substr(0, eq), value = spec.substr(eq + 1);
  ParameterList* list = &params;
  const ParameterList* validList = &valid;
  std::string name;
  std::stringstream ss(path);
  std::vector<std::string> parts;
  for (std::string part; std::getline(ss, part, '/');) parts.push_back(part);
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    list = &list->sublist(parts[i]);
    // Each of the scene's structures has the keys of the valid list's one.
    const std::string validName =
        validList && validList->isSublist(kStructureName) ? kStructureName : parts[i];
    validList =
        validList && validList->isSublist(validName) ? &validList->sublist(validName) : nullptr;
  }
  name = parts.back();
  const Teuchos::ParameterEntry* typed = list->getEntryPtr(name);
  if (!typed && validList) typed = validList->getEntryPtr(name);
  const auto invalid = [&](const std::string& why) {
    return InputError("--set '" + spec + "': '" + path + "' " + why);
  };
  // The elements of "{a, b, c}", numbers read as strictly as the XML's; `type` "": text.
  const auto elements = [&](const std::string& type) {
    const auto open = value.find('{'), close = value.rfind('}');
    if (open != 0 || close != value.size() - 1)
      throw invalid("must be " + typeInWords(*typed) + ", not '" + value + "'");
    std::vector<std::string> items;
    std::stringstream text(value.substr(1, value.size() - 2));
    for (std::string item; std::getline(text, item, ',');) {
      const std::string why = type.empty() ? "" : numberProblem(type, item);
      if (!why.empty())
        throw invalid("element " + std::to_string(items.size()) + " " + why + " ('" +
                      trimmed(item) + "')");
      items.push_back(trimmed(item));
    }
    return items;
  };
  // The text is checked already; strtod also takes what std::stod refuses (subnormals).
  const auto real = [](const std::string& text) { return std::strtod(text.c_str(), nullptr); };
  const std::string scalar = typed && typed->isType<int>()      ? "int"
                             : typed && typed->isType<double>() ? "double"
                                                                : "";
  if (!scalar.empty()) {
    const std::string why = numberProblem(scalar, value);
    if (!why.empty()) throw invalid(why + " ('" + value + "')");
    if (scalar == "int")
      list->set(name, std::stoi(value));
    else
      list->set(name, real(value));
  } else if (typed && typed->isType<bool>()) {
    if (value != "true" && value != "false")
      throw invalid("must be true or false, not '" + value + "'");
    list->set(name, value == "true");
  } else if (typed && typed->isType<Teuchos::Array<double>>()) {
    Teuchos::Array<double> array;
    for (const auto& item : elements("double")) array.push_back(real(item));
    list->set(name, array);
  } else if (typed && typed->isType<Teuchos::Array<int>>()) {
    Teuchos::Array<int> array;
    for (const auto& item : elements("int")) array.push_back(std::stoi(item));
    list->set(name, array);
  } else if (typed && typed->isType<Teuchos::Array<std::string>>()) {
    Teuchos::Array<std::string> array;
    for (const auto& item : elements("")) array.push_back(item);
    list->set(name, array);
  } else {
    list->set(name, value);
  }
}

}  // namespace

void applyOverrides(ParameterList& params, const ParameterList& valid,
                    const std::vector<std::string>& specs, io::KeyLocator& where) {
  for (const auto& spec : specs) {
    // The two ways to say how long a run is: an override of one replaces the file's other.
    auto& time = params.sublist("Time Integration");
    for (const auto& [given, other] :
         {std::pair{"End Time", "Number of Steps"}, std::pair{"Number of Steps", "End Time"}})
      if (spec.rfind(std::string("Time Integration/") + given + "=", 0) == 0)
        time.remove(other, false);
    applyOverride(params, valid, spec);
    where.overridden(spec.substr(0, spec.find('=')), spec);
  }
}

}  // namespace hooke

#include "hooke/scene/validation.hpp"

#include "hooke/core/error.hpp"
#include "hooke/scene/scene_parameters.hpp"
#include "hooke/scene/structures.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

namespace hooke {

namespace {

using io::KeyLocator;
using io::numberProblem;
using io::trimmed;
using Teuchos::ParameterList;

std::string joinNames(const ParameterList& list) {
  std::string names;
  for (auto it = list.begin(); it != list.end(); ++it)
    names += (names.empty() ? "'" : ", '") + list.name(it) + "'";
  return names;
}

/// YAML reads `1` as an integer, where the key may want a number: every integer (and array of
/// integers) whose key, in `valid`, is a number becomes one. The Trilinos lists too, as far as
/// their valid lists (Stratimikos's, Belos's, Ifpack2's) know their keys.
void integersAsNumbers(ParameterList& user, const ParameterList& valid) {
  for (auto it = user.begin(); it != user.end(); ++it) {
    const std::string& name = user.name(it);
    // Each of the scene's structures has the keys of the valid list's one.
    const std::string validName =
        !valid.isParameter(name) && valid.isSublist(kStructureName) ? kStructureName : name;
    if (!valid.isParameter(validName)) continue;
    const auto& expected = valid.getEntry(validName);
    if (user.isSublist(name) && expected.isList()) {
      integersAsNumbers(user.sublist(name), valid.sublist(validName));
    } else if (user.isType<int>(name) && expected.isType<double>()) {
      user.set(name, static_cast<double>(user.get<int>(name)));
    } else if (user.isType<Teuchos::Array<int>>(name) &&
               expected.isType<Teuchos::Array<double>>()) {
      const auto& integers = user.get<Teuchos::Array<int>>(name);
      user.set(name, Teuchos::Array<double>(integers.begin(), integers.end()));
    }
  }
}

/// A value of another type than the key's (Teuchos would say only "stod" of a string where a
/// number belongs).
void checkType(ParameterList& user, const std::string& name,
               const Teuchos::ParameterEntry& expected, const std::string& key,
               const KeyLocator& where) {
  const auto& given = user.getEntry(name);
  if (given.getAny(false).type() == expected.getAny(false).type()) return;
  if (given.isType<long long>() && expected.isType<int>())
    throw where.error(key, "'" + key + "' is out of range for int",
                      std::to_string(user.get<long long>(name)));
  // YAML reads an array with one element that is not a number as an array of text.
  if (given.isType<Teuchos::Array<std::string>>() &&
      (expected.isType<Teuchos::Array<double>>() || expected.isType<Teuchos::Array<int>>())) {
    const auto& items = user.get<Teuchos::Array<std::string>>(name);
    const std::string element = expected.isType<Teuchos::Array<int>>() ? "int" : "double";
    for (Teuchos_Ordinal i = 0; i < items.size(); ++i) {
      const std::string why = numberProblem(element, items[i]);
      if (!why.empty())
        throw where.error(key, "'" + key + "': element " + std::to_string(i) + " " + why, items[i]);
    }
  }
  std::ostringstream text;
  given.getAny(false).print(text);
  const bool yaml = where.infersTypes();
  throw where.error(
      key,
      "'" + key + "' must be " + typeInWords(expected, yaml) + ", not " + typeInWords(given, yaml),
      text.str());
}

void checkKnownKeys(ParameterList& user, const ParameterList& valid, const std::string& path,
                    const KeyLocator& where) {
  for (auto it = user.begin(); it != user.end(); ++it) {
    const std::string& name = user.name(it);
    const std::string key = path + name;
    if (!valid.isParameter(name))
      throw where.error(key, "unknown key '" + key + "'; the valid keys in '" +
                                 (path.empty() ? "the top level" : path) +
                                 "' are: " + joinNames(valid));
    if (user.isSublist(name) != valid.isSublist(name))
      throw where.error(key,
                        "'" + key + "' must be " +
                            (valid.isSublist(name) ? "a sublist" : "a parameter, not a sublist"));
    if (!user.isSublist(name)) checkType(user, name, valid.getEntry(name), key, where);
    if (user.isSublist(name) && !kOpaqueLists.count(key + "/"))
      checkKnownKeys(user.sublist(name), valid.sublist(name), key + "/", where);
  }
}

/// Longer than any value a scene needs (a path is at most 4096 bytes on Linux); messages quote
/// values, and Teuchos's and std::regex's handling of them is not made for megabytes.
constexpr std::size_t kMaxValueLength = 4096;

/// Every number finite and every text of a sane length, in every sublist.
void checkValues(const ParameterList& list, const std::string& path, const KeyLocator& where) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string key = path + list.name(it);
    if (list.isSublist(list.name(it))) {
      checkValues(list.sublist(list.name(it)), key + "/", where);
    } else if (list.isType<std::string>(list.name(it)) &&
               list.get<std::string>(list.name(it)).size() > kMaxValueLength) {
      throw where.error(key,
                        "'" + key + "' is " +
                            std::to_string(list.get<std::string>(list.name(it)).size()) +
                            " characters long, more than the " + std::to_string(kMaxValueLength) +
                            " any value needs",
                        list.get<std::string>(list.name(it)));
    } else if (list.isType<double>(list.name(it))) {
      const double v = list.get<double>(list.name(it));
      if (!std::isfinite(v))
        throw where.error(key, "'" + key + "' must be a finite number", std::to_string(v));
    } else if (list.isType<Teuchos::Array<double>>(list.name(it))) {
      const auto& array = list.get<Teuchos::Array<double>>(list.name(it));
      for (Teuchos_Ordinal i = 0; i < array.size(); ++i)
        if (!std::isfinite(array[i]))
          throw where.error(
              key, "'" + key + "': element " + std::to_string(i) + " must be a finite number",
              std::to_string(array[i]));
    }
  }
}

/// A Teuchos validation error as "file:line: 'Sublist/Key': why (with the value)".
/// A key of Teuchos's "A->B->C" form as Hooke's "B/C" (the root list is anonymous).
std::string keyPath(std::string list, const std::string& name) {
  const std::string root = "ANONYMOUS";
  if (list.rfind(root, 0) == 0) list = list.substr(root.size());
  for (size_t at; (at = list.find("->")) != std::string::npos;) list.replace(at, 2, "/");
  if (!list.empty() && list.front() == '/') list.erase(0, 1);
  return (list.empty() ? "" : list + "/") + name;
}

/// A Teuchos validation error in Hooke's words: "file:line: 'Sublist/Key' must be ... (found:
/// 'value')".
InputError validationError(const std::string& path, const KeyLocator& where,
                           const std::string& message) {
  std::smatch m;
  static const std::regex named(R"re(The "([^"]+)" parameter in the "([^"]+)" sublist)re");
  static const std::regex unrecognized(
      R"re(the value "([^"]*)" is not recognized for the parameter "([^"]+)"\s+in the sublist "([^"]+)"\.?\s*Valid values include:\s*\{([^}]*)\})re");
  static const std::regex range(R"(Min: (\S+) Max: (\S+) Value entered: (\S+))");
  const std::string reason = trilinosReason(message);
  if (std::regex_search(reason, m, unrecognized)) {
    const std::string key = keyPath(m[3].str(), m[2].str());
    std::string choices = std::regex_replace(trimmed(m[4].str()), std::regex(R"("\s+")"), ", ");
    choices.erase(std::remove(choices.begin(), choices.end(), '"'), choices.end());
    return where.error(key, "'" + key + "' must be one of: " + choices, m[1].str());
  }
  if (!std::regex_search(message, m, named)) return InputError::at(path, 0, reason);
  const std::string key = keyPath(m[2].str(), m[1].str());
  if (std::regex_search(reason, m, range)) {
    const double min = std::strtod(m[1].str().c_str(), nullptr);
    const double max = std::strtod(m[2].str().c_str(), nullptr);
    const bool noMax = max >= std::numeric_limits<double>::max() || max >= INT_MAX;
    const std::string bound = min > 0 && min <= std::numeric_limits<double>::min() && noMax
                                  ? "positive"
                              : noMax ? "at least " + m[1].str()
                                      : "between " + m[1].str() + " and " + m[2].str();
    return where.error(key, "'" + key + "' must be " + bound, m[3].str());
  }
  std::string why = reason;
  const auto error = why.find("Error:");
  if (error != std::string::npos) why = why.substr(error + 7);
  return where.error(key, "'" + key + "': " + why);
}

/// A Mesh File's structure gives neither vertex nor spring files, and the stiffness its springs
/// take; a Mesh Density needs a mesh (`prefix` names its keys: "Scene/" or
/// "Scene/Structures/<name>/").
void checkMeshKeys(const ParameterList& keys, const std::string& prefix, const KeyLocator& where) {
  if (keys.get<std::string>("Mesh File").empty()) {
    if (keys.get<double>("Mesh Density") > 0)
      throw where.error(prefix + "Mesh Density",
                        "'" + prefix + "Mesh Density' lumps the masses of a mesh's nodes, and " +
                            prefix.substr(0, prefix.size() - 1) +
                            " gives no Mesh File; leave it out (Node Mass or a Mass File gives "
                            "the masses)");
    return;
  }
  for (const char* other : {"Vertex File", "Spring File"})
    if (!keys.get<std::string>(other).empty())
      throw where.error(prefix + other, "'" + prefix + other + "' and '" + prefix +
                                            "Mesh File' both give the nodes; give one of them");
  if (keys.get<double>("Uniform Spring Stiffness") < 0)
    throw where.error(prefix + "Mesh File",
                      "'" + prefix + "Mesh File': a mesh's springs take their stiffness from '" +
                          prefix + "Uniform Spring Stiffness'; give it (>= 0)");
}

/// Scene/Structures, taken out of `params`, each structure checked and filled in against one
/// structure's keys: the scene names the structures, so Teuchos cannot check the list whole.
/// Empty when the scene lists none.
std::optional<ParameterList> takeStructures(ParameterList& params, const ParameterList& valid,
                                            const std::string& path, const KeyLocator& where) {
  if (!params.isSublist("Scene") || !params.sublist("Scene").isSublist("Structures"))
    return std::nullopt;
  auto& scene = params.sublist("Scene");
  ParameterList structures = scene.sublist("Structures");
  scene.remove("Structures");
  if (structures.numParams() == 0)
    throw where.error("Scene/Structures",
                      "'Scene/Structures' lists no structure; give a sublist for each");
  if (scene.isSublist("Generator"))
    throw where.error("Scene/Generator",
                      "Scene: give either a Generator sublist or Structures, not both");
  const auto& one = valid.sublist("Scene").sublist("Structures").sublist(kStructureName);
  for (auto it = one.begin(); it != one.end(); ++it)
    if (scene.isParameter(one.name(it)))
      throw where.error("Scene/" + one.name(it),
                        "'Scene/" + one.name(it) +
                            "' is a structure's key: with Scene/Structures each structure "
                            "gives its own, as Scene/Structures/<name>/" +
                            one.name(it));
  for (auto it = structures.begin(); it != structures.end(); ++it) {
    const std::string key = "Scene/Structures/" + structures.name(it);
    if (!structures.isSublist(structures.name(it)))
      throw where.error(key, "'" + key + "' must be a sublist: one for each structure");
    if (trimmed(structures.name(it)).empty())
      throw where.error(key, "a structure needs a name that is not blank, as its outputs name it");
    if (structures.name(it).find('/') != std::string::npos)
      throw where.error(key,
                        "a structure's name may not hold '/', which --set and messages put "
                        "between a key's sublists");
    auto& structure = structures.sublist(structures.name(it));
    checkKnownKeys(structure, one, key + "/", where);
    checkValues(structure, key + "/", where);
    try {
      structure.validateParametersAndSetDefaults(one);
    } catch (const std::exception& e) {
      throw validationError(path, where, e.what());
    }
    checkMeshKeys(structure, key + "/", where);
    if (structure.get<std::string>("Vertex File").empty() &&
        structure.get<std::string>("Mesh File").empty())
      throw where.error(key + "/Vertex File", "'" + key +
                                                  "' gives no Vertex File (nor Mesh File); every "
                                                  "structure needs one");
  }
  return structures;
}

/// Each structure's effect file is read by an effect, which acts only if the scene names it.
void checkStructureEffects(const ParameterList& structures,
                           const std::set<std::string>& namedEffects, const KeyLocator& where) {
  for (auto it = structures.begin(); it != structures.end(); ++it)
    for (const auto& effectFile : kStructureEffectFiles) {
      const std::string key = "Scene/Structures/" + structures.name(it) + "/" + effectFile.key;
      if (!structures.sublist(structures.name(it)).get<std::string>(effectFile.key).empty() &&
          !namedEffects.count(effectFile.effect))
        throw where.error(key, "'" + key + "' is read by Scene/Effects/" + effectFile.effect +
                                   ", which the scene does not name; add <ParameterList name=\"" +
                                   effectFile.effect + "\"/> to Scene/Effects");
    }
}

}  // namespace

std::string typeInWords(const Teuchos::ParameterEntry& entry, bool yaml) {
  const auto written = [yaml](const std::string& words, const std::string& xmlType) {
    return yaml ? words : words + " (type=\"" + xmlType + "\")";
  };
  const std::string list = yaml ? "[1, 2, 3]" : "{1, 2, 3}";
  if (entry.isType<double>()) return written("a number", "double");
  if (entry.isType<int>()) return written("an integer", "int");
  if (entry.isType<bool>()) return written("true or false", "bool");
  if (entry.isType<std::string>()) return written("text", "string");
  if (entry.isType<Teuchos::Array<double>>())
    return written("an array of numbers, " + list, "Array(double)");
  if (entry.isType<Teuchos::Array<int>>())
    return written("an array of integers, " + list, "Array(int)");
  if (entry.isType<Teuchos::Array<std::string>>())
    return written("an array of text", "Array(string)");
  return "a " + entry.getAny(false).typeName();
}

void validateScene(ParameterList& params, const ParameterList& valid, const std::string& path,
                   const KeyLocator& where) {
  if (where.infersTypes()) integersAsNumbers(params, valid);
  const auto structures = takeStructures(params, valid, path, where);
  checkKnownKeys(params, valid, "", where);
  // Teuchos fills defaults only into sublists that exist.
  for (const char* name : {"Scene", "Time Integration", "Nonlinear Solver", "Output", "Checkpoint"})
    params.sublist(name);
  params.sublist("Nonlinear Solver").sublist("NOX");
  if (params.isSublist("Scene") && params.sublist("Scene").isParameter("Mass File") &&
      params.sublist("Scene").isParameter("Node Mass"))
    throw where.error("Scene/Mass File", "Scene: give 'Node Mass' or 'Mass File', not both");
  // Teuchos fills in every sublist of the valid list; the scene's choice is what it named.
  std::set<std::string> namedEffects;
  if (params.isSublist("Scene") && params.sublist("Scene").isSublist("Effects")) {
    const auto& effects = params.sublist("Scene").sublist("Effects");
    for (auto it = effects.begin(); it != effects.end(); ++it)
      namedEffects.insert(effects.name(it));
  }
  const auto& time = params.sublist("Time Integration");
  if (time.isParameter("End Time") && time.isParameter("Number of Steps"))
    throw where.error("Time Integration/End Time",
                      "Time Integration: give 'End Time' or 'Number of Steps', not both");
  const bool hasGenerator =
      params.isSublist("Scene") && params.sublist("Scene").isSublist("Generator");
  const bool adaptive = params.sublist("Time Integration").isSublist("Adaptive");
  checkValues(params, "", where);
  try {
    params.validateParametersAndSetDefaults(valid);
  } catch (const std::exception& e) {
    throw validationError(path, where, e.what());
  }
  if (!hasGenerator) params.sublist("Scene").remove("Generator", false);
  auto& scene = params.sublist("Scene");
  if (hasGenerator && !scene.get<std::string>("Mesh File").empty())
    throw where.error("Scene/Mesh File",
                      "Scene: give either a Generator sublist or a Mesh File, not both");
  checkMeshKeys(scene, "Scene/", where);
  const auto lumps = [](const ParameterList& keys) { return keys.get<double>("Mesh Density") > 0; };
  bool lumped = lumps(scene);
  if (structures)
    for (auto it = structures->begin(); it != structures->end(); ++it)
      lumped = lumped || lumps(structures->sublist(structures->name(it)));
  if (lumped && !scene.get<std::string>("Mass File").empty())
    throw where.error("Scene/Mass File",
                      "'Scene/Mass File' and a Mesh Density both give masses; give one of them");
  params.sublist("Scene").remove("Structures", false);
  if (structures) {
    checkStructureEffects(*structures, namedEffects, where);
    params.sublist("Scene").sublist("Structures") = *structures;
  }
  if (!adaptive) params.sublist("Time Integration").remove("Adaptive", false);
  if (const auto& shift = params.sublist("Scene").get<Teuchos::Array<double>>("Position Shift");
      shift.size() != 3)
    throw where.error(
        "Scene/Position Shift",
        "'Scene/Position Shift' must have 3 components, not " + std::to_string(shift.size()));
  auto& effects = params.sublist("Scene").sublist("Effects");
  std::vector<std::string> unnamed;
  for (auto it = effects.begin(); it != effects.end(); ++it)
    if (!namedEffects.count(effects.name(it))) unnamed.push_back(effects.name(it));
  for (const auto& name : unnamed) effects.remove(name);
}

}  // namespace hooke

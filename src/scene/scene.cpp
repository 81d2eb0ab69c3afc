#include "hooke/scene/scene.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/effects/registry.hpp"
#include "hooke/integrators/integrator.hpp"
#include "hooke/io/generators.hpp"
#include "hooke/io/input_file.hpp"
#include "hooke/io/network_files.hpp"
#include "hooke/io/parameter_text.hpp"
#include "hooke/network/partition.hpp"
#include "hooke/output/checkpoint.hpp"
#include "hooke/output/run_output.hpp"
#include "hooke/scene/structures.hpp"
#include "hooke/solvers/linear_solver.hpp"
#include "hooke/solvers/newton_solver.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

namespace hooke {

namespace {

namespace fs = std::filesystem;
using io::KeyLocator;
using io::numberProblem;
using io::trimmed;
using Teuchos::ParameterList;

/// Sublists handed to Trilinos as they are; Trilinos validates them itself.
const std::set<std::string> kOpaqueLists = {"Nonlinear Solver/NOX/", "Linear Solver/"};

/// Scene/Structures's one sublist in the valid list, which stands for each of the scene's.
const char* const kStructureName = "(structure name)";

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

std::string joinNames(const ParameterList& list) {
  std::string names;
  for (auto it = list.begin(); it != list.end(); ++it)
    names += (names.empty() ? "'" : ", '") + list.name(it) + "'";
  return names;
}

/// How a scene writes a value of `entry`'s type, for messages: in XML the type is named, in
/// YAML (`yaml`) it is read off the value.
std::string typeInWords(const Teuchos::ParameterEntry& entry, bool yaml = false) {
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
  // The elements of "{a, b, c}", each read as strictly as the XML's numbers.
  const auto elements = [&](const std::string& type) {
    const auto open = value.find('{'), close = value.rfind('}');
    if (open != 0 || close != value.size() - 1)
      throw invalid("must be " + typeInWords(*typed) + ", not '" + value + "'");
    std::vector<std::string> items;
    std::stringstream text(value.substr(1, value.size() - 2));
    for (std::string item; std::getline(text, item, ',');) {
      const std::string why = numberProblem(type, item);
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
  } else {
    list->set(name, value);
  }
}

/// The files `list` names (the keys ending in "File", in every sublist), as the readers find them.
void collectFiles(const ParameterList& list, const std::string& directory,
                  std::vector<std::string>& files) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    if (list.isSublist(name)) {
      collectFiles(list.sublist(name), directory, files);
    } else if (name.size() >= 4 && name.compare(name.size() - 4, 4, "File") == 0 &&
               list.isType<std::string>(name) && !list.get<std::string>(name).empty()) {
      files.push_back(io::inputPath(directory, list.get<std::string>(name)));
    }
  }
}

std::string shortNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// A planar run holds z: what an effect is given along z alone does nothing, which is worth a
/// word (the default gravity points along z).
std::vector<std::string> planarWarnings(const ParameterList& params) {
  std::vector<std::string> warnings;
  const auto& scene = params.sublist("Scene");
  if (scene.get<int>("Dimension") != 2 || !scene.isSublist("Effects")) return warnings;
  const auto& effects = scene.sublist("Effects");
  if (effects.isSublist("Gravity")) {
    const auto& g = effects.sublist("Gravity").get<Teuchos::Array<double>>("Acceleration");
    if (g.size() == 3 && g[2] != 0)
      warnings.push_back(
          "Scene/Dimension is 2, so z is held: the z component of "
          "Scene/Effects/Gravity/Acceleration (" +
          shortNumber(g[2]) + ") moves nothing; give gravity in the plane, e.g. {0, -9.81, 0}");
  }
  if (effects.isSublist("Ground")) {
    const auto& n = effects.sublist("Ground").get<Teuchos::Array<double>>("Normal");
    if (n.size() == 3 && n[0] == 0 && n[1] == 0)
      warnings.push_back(
          "Scene/Dimension is 2, so z is held: Scene/Effects/Ground/Normal points "
          "along z and the ground stops nothing; give a normal in the plane");
  }
  return warnings;
}

/// A Mesh File's structure gives neither vertex nor spring files, and the stiffness its springs
/// take (`prefix` names its keys: "Scene/" or "Scene/Structures/<name>/").
void checkMeshKeys(const ParameterList& keys, const std::string& prefix, const KeyLocator& where) {
  if (keys.get<std::string>("Mesh File").empty()) return;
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

/// Checks the keys, fills in every default and checks the values: the one path every scene,
/// from a file or from code, goes through.
void validate(ParameterList& params, const ParameterList& valid, const std::string& path,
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

/// Rank 0's node groups on every rank: their names (each ended by a NUL), sizes and nodes.
void broadcastNodeGroups(const Teuchos::Comm<int>& comm,
                         std::map<std::string, std::vector<std::int64_t>>& groups) {
  std::vector<char> names;
  std::vector<std::int64_t> sizes, nodes;
  for (const auto& [name, members] : groups) {
    names.insert(names.end(), name.begin(), name.end());
    names.push_back('\0');
    sizes.push_back(static_cast<std::int64_t>(members.size()));
    nodes.insert(nodes.end(), members.begin(), members.end());
  }
  broadcastVector(comm, names);
  broadcastVector(comm, sizes);
  broadcastVector(comm, nodes);
  groups.clear();
  std::size_t name = 0, node = 0;
  for (const auto size : sizes) {
    const std::string key(names.data() + name);
    name += key.size() + 1;
    groups[key].assign(nodes.begin() + static_cast<std::ptrdiff_t>(node),
                       nodes.begin() + static_cast<std::ptrdiff_t>(node + size));
    node += static_cast<std::size_t>(size);
  }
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

Scene makeScene(Network network, Teuchos::RCP<Teuchos::ParameterList> params,
                bool integersAsNumbers) {
  Scene scene;
  scene.path = "(scene built in code)";
  scene.directory = ".";
  // The network is given whole: the keys that read, build or change one would be ignored.
  if (params->isSublist("Scene")) {
    const auto& sceneList = params->sublist("Scene");
    for (auto it = sceneList.begin(); it != sceneList.end(); ++it)
      if (sceneList.name(it) != "Effects")
        throw InputError::at(scene.path, 0,
                             "'Scene/" + sceneList.name(it) +
                                 "' describes the network, which is given here (in code, or as "
                                 "arrays): only 'Scene/Effects' applies; leave it out");
  }
  if (!params->isSublist("Linear Solver"))
    params->set("Linear Solver", *defaultLinearSolverParameters());
  validate(*params, *validSceneParameters(), scene.path,
           io::KeyLocator(scene.path, integersAsNumbers));
  network.check(scene.path);
  scene.params = params;
  scene.network = std::move(network);
  return scene;
}

Teuchos::RCP<ParameterList> readSceneParameters(const std::string& text, const std::string& path,
                                                const SceneOptions& options,
                                                const std::string& linearSolverText) {
  auto [params, where, rootName] = io::parseParameterText(text, path);
  const auto valid = validSceneParameters();
  // Teuchos reads the one top-level key as the list's name, and its sublists as the scene's.
  if (valid->isSublist(rootName))
    throw InputError::at(path, 1,
                         "the top-level key '" + rootName +
                             "' is taken as the name of the whole list; put the scene's lists "
                             "under one key, as 'Hooke:' with '" +
                             rootName + ":' indented below");

  // Overrides of single solver keys refine the --linear-solver file's list, or Hooke's default
  // list, rather than replace it.
  if (!options.linearSolverFile.empty()) {
    const auto solver = io::parseParameterText(linearSolverText, options.linearSolverFile).params;
    params->set("Linear Solver",
                solver->isSublist("Linear Solver") ? solver->sublist("Linear Solver") : *solver);
  } else if (!params->isSublist("Linear Solver")) {
    params->set("Linear Solver", *defaultLinearSolverParameters());
  }
  for (const auto& spec : options.overrides) {
    // The two ways to say how long a run is: an override of one replaces the file's other.
    auto& time = params->sublist("Time Integration");
    for (const auto& [given, other] :
         {std::pair{"End Time", "Number of Steps"}, std::pair{"Number of Steps", "End Time"}})
      if (spec.rfind(std::string("Time Integration/") + given + "=", 0) == 0)
        time.remove(other, false);
    applyOverride(*params, *valid, spec);
    where.overridden(spec.substr(0, spec.find('=')), spec);
  }
  if (!options.outputDirectory.empty())
    params->sublist("Output").set("Directory", options.outputDirectory);

  validate(*params, *valid, path, where);
  return params;
}

Scene loadScene(const std::string& path, const SceneOptions& options,
                const Teuchos::Comm<int>& comm) {
  Scene scene;
  scene.path = path;
  scene.directory = fs::path(path).parent_path().string();
  if (scene.directory.empty()) scene.directory = ".";

  // Rank 0 reads every input: the other ranks may not see the same folders.
  const auto readOnRoot = [&](const std::string& file) {
    std::vector<char> buffer;
    onRootOrThrow(comm, [&] {
      const std::string text = io::readTextFile(file);
      buffer.assign(text.begin(), text.end());
    });
    broadcastVector(comm, buffer);
    return std::string(buffer.begin(), buffer.end());
  };
  const std::string text = readOnRoot(path);
  const std::string solverText =
      options.linearSolverFile.empty() ? std::string() : readOnRoot(options.linearSolverFile);
  everyRankOrThrow(comm,
                   [&] { scene.params = readSceneParameters(text, path, options, solverText); });
  const auto& params = scene.params;
  scene.warnings = planarWarnings(*params);
  for (auto& warning : unusedPreconditionerLists(params->sublist("Linear Solver")))
    scene.warnings.push_back(std::move(warning));
  printWarnings(comm, scene.warnings);
  scene.commandLine = options.commandLine;
  scene.linearSolverPath = options.linearSolverFile.empty() ? path : options.linearSolverFile;
  scene.inputs = {path};
  if (!options.linearSolverFile.empty()) scene.inputs.push_back(options.linearSolverFile);
  collectFiles(params->sublist("Scene"), scene.directory, scene.inputs);

  // Generators are deterministic, so every rank builds its own copy; files are read once.
  const bool hasGenerator = params->sublist("Scene").isSublist("Generator");
  const std::size_t before = scene.warnings.size();
  const auto& sceneList = params->sublist("Scene");
  if (hasGenerator) {
    everyRankOrThrow(comm, [&] {
      scene.network = readNetwork(sceneList, scene.directory, path, scene.warnings);
    });
    printWarnings(comm, scene.warnings, before);
  } else {
    onRootOrThrow(comm, [&] {
      scene.network = readNetwork(sceneList, scene.directory, path, scene.warnings);
      noteUnreadStructureFiles(sceneList, scene.directory, scene.inputs, scene.warnings);
    });
    printWarnings(comm, scene.warnings, before);
    auto& net = scene.network;
    broadcastVector(comm, net.positions);
    broadcastVector(comm, net.velocities);
    broadcastVector(comm, net.masses);
    broadcastVector(comm, net.linkNodes);
    broadcastVector(comm, net.stiffness);
    broadcastVector(comm, net.restLength);
    net.dimension = sceneList.get<int>("Dimension");
    // The counts are rank 0's; the rest every rank has in the parameters.
    std::vector<std::int64_t> counts{net.numMassivePoints};
    for (const auto& structure : net.structures) counts.push_back(structure.numNodes);
    broadcastVector(comm, counts);
    net.numMassivePoints = counts.at(0);
    broadcastNodeGroups(comm, net.nodeGroups);
    if (comm.getRank() != 0) {
      net.structures = listStructures(sceneList, scene.directory);
      std::int64_t first = 0;
      for (std::size_t s = 0; s < net.structures.size(); ++s) {
        net.structures[s].firstNode = first;
        net.structures[s].numNodes = counts.at(s + 1);
        first += counts.at(s + 1);
      }
    }
  }
  return scene;
}

}  // namespace hooke

#include "hooke/scene/scene.hpp"

#include "hooke/core/collective.hpp"
#include "hooke/core/error.hpp"
#include "hooke/effects/registry.hpp"
#include "hooke/integrators/integrator.hpp"
#include "hooke/io/generators.hpp"
#include "hooke/io/input_file.hpp"
#include "hooke/io/network_files.hpp"
#include "hooke/output/run_output.hpp"
#include "hooke/simulation/simulation.hpp"
#include "hooke/solvers/linear_solver.hpp"
#include "hooke/solvers/newton_solver.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Teuchos_XMLParameterListReader.hpp>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

namespace hooke {

namespace {

namespace fs = std::filesystem;
using Teuchos::ParameterList;

/// Sublists handed to Trilinos as they are; Trilinos validates them itself.
const std::set<std::string> kOpaqueLists = {"Nonlinear Solver/NOX/", "Linear Solver/"};

/// A sublist with documentation (ParameterList::set would drop the doc string of a list).
void setSublist(ParameterList& parent, const std::string& name, const ParameterList& list,
                const std::string& doc) {
  parent.sublist(name, false, doc).setParameters(list);
}

Teuchos::RCP<ParameterList> validSceneSublist() {
  auto valid = Teuchos::rcp(new ParameterList("Scene"));
  // Checks the type only: a missing file is reported by its reader, with its path.
  const auto fileName = Teuchos::rcp(new Teuchos::FileNameValidator(false));
  valid->set("Vertex File", "",
             "IBAMR .vertex file (first line N, then x y z a line), relative to the XML file's "
             "folder; give this or a Generator sublist",
             fileName);
  valid->set("Spring File", "",
             "IBAMR .spring file (first line M, then i j stiffness rest_length a line), relative "
             "to the XML file's folder; omit for free particles",
             fileName);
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
  // IBAMR's structure keys (IBStandardInitializer's input database), for files written for them.
  const auto number = Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>());
  valid->set("Uniform Spring Stiffness", -1.0,
             "IBAMR's uniform_spring_stiffness: when >= 0, the stiffness of every spring; "
             "negative: each spring's own",
             number);
  valid->set("Uniform Spring Rest Length", -1.0,
             "IBAMR's uniform_spring_rest_length: when >= 0, the rest length of every spring (not "
             "scaled by Length Scale Factor); negative: each spring's own",
             number);
  valid->set("Length Scale Factor", 1.0,
             "IBAMR's length_scale_factor (> 0): vertex positions and spring rest lengths are "
             "multiplied by it",
             positive);
  valid->set("Position Shift", Teuchos::Array<double>(3, 0.0),
             "IBAMR's posn_shift: added to every vertex position before the scaling (IBAMR: "
             "X = Length Scale Factor (X + Position Shift)), three components",
             Teuchos::rcp(new Teuchos::ArrayNumberValidator<double>(number)));
  valid->set("Massive Points File", "",
             "IBAMR .mass file (first line M, then 'i mass kappa' a line): node i carries a "
             "massive point (IBAMR's PenaltyIBMethod), a node of that mass tied to it by a "
             "zero-rest-length spring of stiffness kappa; massive points are appended after the "
             "structure's nodes, their springs after its springs",
             fileName);
  valid->set("Uniform Boundary Mass", -1.0,
             "IBAMR's uniform_bdry_mass: when >= 0, every node's massive point has this mass "
             "(0: none), Massive Points File or not; negative: the file's",
             number);
  valid->set("Uniform Boundary Mass Stiffness", -1.0,
             "IBAMR's uniform_bdry_mass_stiffness: when >= 0, the stiffness of every massive "
             "point's spring; negative: the file's",
             number);
  setSublist(*valid, "Effects", *EffectRegistry::builtIn().validParameters(),
             "The effects the scene simulates, one sublist each; an effect not named here is "
             "never built. Springs exist whenever there are links");
  setSublist(*valid, "Generator", *io::validGeneratorParameters(),
             "A built-in network instead of Vertex and Spring files");
  return valid;
}

/// Finds the line of a key in the XML text, so errors can point at it.
class XmlLocator {
 public:
  XmlLocator(std::string file, const std::string& text) : file_(std::move(file)) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }
  /// The first line naming `key` after the line naming its parent sublist (0 if not found).
  long line(const std::string& path) const {
    std::vector<std::string> parts;
    std::stringstream ss(path);
    for (std::string part; std::getline(ss, part, '/');)
      if (!part.empty()) parts.push_back(part);
    size_t from = 0;
    long found = 0;
    for (const auto& part : parts) {
      const std::string needle = "name=\"" + part + "\"";
      found = 0;
      for (size_t i = from; i < lines_.size(); ++i)
        if (lines_[i].find(needle) != std::string::npos) {
          found = static_cast<long>(i + 1);
          from = i + 1;
          break;
        }
      if (!found) return 0;
    }
    return found;
  }
  /// The first line after line `after` (1-based) naming `name`; 0 if none.
  long nextLine(long after, const std::string& name) const {
    const std::string needle = "name=\"" + name + "\"";
    for (size_t i = static_cast<size_t>(std::max(after, 0L)); i < lines_.size(); ++i)
      if (lines_[i].find(needle) != std::string::npos) return static_cast<long>(i + 1);
    return 0;
  }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> lines_;
};

std::string joinNames(const ParameterList& list) {
  std::string names;
  for (auto it = list.begin(); it != list.end(); ++it)
    names += (names.empty() ? "'" : ", '") + list.name(it) + "'";
  return names;
}

/// How a scene writes a value of `entry`'s type, for messages.
std::string typeInWords(const Teuchos::ParameterEntry& entry) {
  if (entry.isType<double>()) return "a number (type=\"double\")";
  if (entry.isType<int>()) return "an integer (type=\"int\")";
  if (entry.isType<bool>()) return "true or false (type=\"bool\")";
  if (entry.isType<std::string>()) return "text (type=\"string\")";
  if (entry.isType<Teuchos::Array<double>>())
    return "an array of numbers, {1, 2, 3} (type=\"Array(double)\")";
  if (entry.isType<Teuchos::Array<int>>())
    return "an array of integers, {1, 2, 3} (type=\"Array(int)\")";
  return "a " + entry.getAny(false).typeName();
}

/// A value of another type than the key's (Teuchos would say only "stod" of a string where a
/// number belongs).
void checkType(const Teuchos::ParameterEntry& given, const Teuchos::ParameterEntry& expected,
               const std::string& key, const XmlLocator& where) {
  if (given.getAny(false).type() == expected.getAny(false).type()) return;
  std::ostringstream text;
  given.getAny(false).print(text);
  throw InputError::at(
      where.file(), where.line(key),
      "'" + key + "' must be " + typeInWords(expected) + ", not " + typeInWords(given), text.str());
}

void checkKnownKeys(const ParameterList& user, const ParameterList& valid, const std::string& path,
                    const XmlLocator& where) {
  for (auto it = user.begin(); it != user.end(); ++it) {
    const std::string& name = user.name(it);
    const std::string key = path + name;
    if (!valid.isParameter(name))
      throw InputError::at(where.file(), where.line(key),
                           "unknown key '" + key + "'; the valid keys in '" +
                               (path.empty() ? "the top level" : path) +
                               "' are: " + joinNames(valid));
    if (user.isSublist(name) != valid.isSublist(name))
      throw InputError::at(
          where.file(), where.line(key),
          "'" + key + "' must be " +
              (valid.isSublist(name) ? "a sublist" : "a parameter, not a sublist"));
    if (!user.isSublist(name)) checkType(user.getEntry(name), valid.getEntry(name), key, where);
    if (user.isSublist(name) && !kOpaqueLists.count(key + "/"))
      checkKnownKeys(user.sublist(name), valid.sublist(name), key + "/", where);
  }
}

void checkFinite(const ParameterList& list, const std::string& path, const XmlLocator& where) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string key = path + list.name(it);
    if (list.isSublist(list.name(it))) {
      checkFinite(list.sublist(list.name(it)), key + "/", where);
    } else if (list.isType<double>(list.name(it))) {
      const double v = list.get<double>(list.name(it));
      if (!std::isfinite(v))
        throw InputError::at(where.file(), where.line(key), "'" + key + "' must be a finite number",
                             std::to_string(v));
    }
  }
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return std::string();
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

/// Why `text` is not one number of the Teuchos XML `type`; "" if it is, or if `type` is not a
/// number type Hooke reads.
std::string numberProblem(const std::string& type, const std::string& text) {
  const bool real = type == "double", integer = type == "int" || type == "long long";
  if (!real && !integer) return "";
  const std::string number = trimmed(text);
  char* end = nullptr;
  errno = 0;
  if (real) {
    const double value = std::strtod(number.c_str(), &end);
    if (number.empty() || end != number.c_str() + number.size()) return "is not a number";
    if (!std::isfinite(value)) return "must be a finite number";
    return "";
  }
  const long long value = std::strtoll(number.c_str(), &end, 10);
  if (number.empty() || end != number.c_str() + number.size()) return "is not an integer";
  const bool overflows = errno == ERANGE || (type == "int" && (value < INT_MIN || value > INT_MAX));
  return overflows ? "is out of range for " + type : "";
}

/// Sublists nested deeper than any scene needs: the checks below recurse, and thousands of
/// levels would overflow the stack.
constexpr int kMaxDepth = 64;

/// Refuses, before anything recurses into it, an XML list nested deeper than kMaxDepth and a
/// key given twice in one list (Teuchos would keep the last without a word).
void checkStructure(const Teuchos::XMLObject& xml, const XmlLocator& where) {
  struct Level {
    const Teuchos::XMLObject* list;
    std::string path;
    int depth;
  };
  std::vector<Level> pending = {{&xml, "", 0}};
  while (!pending.empty()) {
    const Level level = pending.back();
    pending.pop_back();
    if (level.depth > kMaxDepth)
      throw InputError::at(where.file(), where.line(level.path),
                           "sublists nested more than " + std::to_string(kMaxDepth) + " deep");
    std::set<std::string> names;
    for (int i = 0; i < level.list->numChildren(); ++i) {
      const auto& child = level.list->getChild(i);
      if (!child.hasAttribute("name")) continue;
      const std::string& name = child.getAttribute("name");
      const std::string key = level.path + name;
      if (!names.insert(name).second) {
        const long first = where.line(key);
        const long second = where.nextLine(first, name);
        throw InputError::at(
            where.file(), second,
            "'" + key + "' is given twice" +
                (first > 0 ? " (first on line " + std::to_string(first) + ")" : std::string()) +
                "; give it once");
      }
      if (child.getTag() == "ParameterList")
        pending.push_back({&child, key + "/", level.depth + 1});
    }
  }
}

/// Reads every number of an XML parameter list strictly, scalars and arrays, in every sublist
/// (the Trilinos ones too): Teuchos alone takes "0.01abc" for 0.01, "abc" for 0 and an array's
/// "1e999" for the largest double, without a word.
void checkNumbers(const Teuchos::XMLObject& xml, const std::string& path, const XmlLocator& where) {
  for (int i = 0; i < xml.numChildren(); ++i) {
    const auto& child = xml.getChild(i);
    if (!child.hasAttribute("name")) continue;
    const std::string key = path + child.getAttribute("name");
    if (child.getTag() == "ParameterList") {
      checkNumbers(child, key + "/", where);
      continue;
    }
    if (child.getTag() != "Parameter" || !child.hasAttribute("type") ||
        !child.hasAttribute("value"))
      continue;
    const std::string& type = child.getAttribute("type");
    const std::string& value = child.getAttribute("value");
    const std::string arrayOf = "Array(";
    const bool array = type.rfind(arrayOf, 0) == 0 && type.back() == ')';
    const auto open = value.find('{'), close = value.rfind('}');
    if (!array) {
      const std::string why = numberProblem(type, value);
      if (!why.empty())
        throw InputError::at(where.file(), where.line(key), "'" + key + "' " + why, value);
      continue;
    }
    // A malformed array Teuchos reports itself.
    if (open == std::string::npos || close == std::string::npos || close < open ||
        trimmed(value.substr(open + 1, close - open - 1)).empty())
      continue;
    const std::string element = type.substr(arrayOf.size(), type.size() - arrayOf.size() - 1);
    std::stringstream items(value.substr(open + 1, close - open - 1));
    int index = 0;
    for (std::string item; std::getline(items, item, ','); ++index) {
      const std::string why = numberProblem(element, item);
      if (!why.empty())
        throw InputError::at(where.file(), where.line(key),
                             "'" + key + "': element " + std::to_string(index) + " " + why,
                             trimmed(item));
    }
  }
}

/// A parameter list from XML text (`file` names it in messages), its numbers read strictly.
Teuchos::RCP<ParameterList> parseParameterXml(const std::string& text, const std::string& file) {
  const auto invalid = [&](const std::exception& e) {
    const std::string reason = trilinosReason(e.what());
    std::smatch m;
    static const std::regex atLine(R"(at line (\d+))");
    const long line = std::regex_search(reason, m, atLine) ? std::stol(m[1].str()) : 0;
    return InputError::at(file, line, "not a valid Teuchos XML parameter list: " + reason);
  };
  Teuchos::XMLObject xml;
  try {
    xml = Teuchos::StringInputSource(text).getObject();
  } catch (const std::exception& e) {
    throw invalid(e);
  }
  const XmlLocator where(file, text);
  checkStructure(xml, where);
  checkNumbers(xml, "", where);
  // As Teuchos::getParametersFromXmlString does it, so that messages name lists the same way.
  auto params = Teuchos::parameterList();
  try {
    Teuchos::XMLParameterListReader reader;
    reader.setAllowsDuplicateSublists(false);
    params->setParameters(reader.toParameterList(xml));
  } catch (const std::exception& e) {
    throw invalid(e);
  }
  return params;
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
InputError validationError(const std::string& path, const XmlLocator& where,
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
    return InputError::at(path, where.line(key), "'" + key + "' must be one of: " + choices,
                          m[1].str());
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
    return InputError::at(path, where.line(key), "'" + key + "' must be " + bound, m[3].str());
  }
  std::string why = reason;
  const auto error = why.find("Error:");
  if (error != std::string::npos) why = why.substr(error + 7);
  return InputError::at(path, where.line(key), "'" + key + "': " + why);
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
    validList =
        validList && validList->isSublist(parts[i]) ? &validList->sublist(parts[i]) : nullptr;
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

std::string resolve(const std::string& directory, const std::string& file) {
  return fs::path(file).is_absolute() ? file
                                      : (fs::path(directory) / file).lexically_normal().string();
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
      files.push_back(resolve(directory, list.get<std::string>(name)));
    }
  }
}

/// IBAMR finds a structure's files by its name (name.spring, name.beam, ...); Hooke reads only the
/// files a scene names. One lying next to the vertex file that the scene neither reads nor
/// replaces by another file of its kind was likely meant to act, so a warning names it and what
/// would read it.
void noteUnreadStructureFiles(const ParameterList& scene, const std::string& vertexFile,
                              const std::vector<std::string>& inputs,
                              std::vector<std::string>& warnings) {
  const fs::path vertex(vertexFile);
  if (vertex.extension() != ".vertex") return;
  struct Kind {
    const char* extension;
    std::vector<const char*> key;  ///< the scene key that reads a file of this kind, if any
    const char* what;
  };
  static const Kind kKinds[] = {
      {".spring", {"Spring File"}, "give it as Scene/Spring File"},
      {".target",
       {"Effects", "Target Points", "File"},
       "give it as Scene/Effects/Target Points/File"},
      {".anchor",
       {"Effects", "Pinned Nodes", "File"},
       "give it as Scene/Effects/Pinned Nodes/File"},
      {".mass", {"Massive Points File"}, "give it as Scene/Massive Points File"},
      {".beam", {"Effects", "Beams", "File"}, "give it as Scene/Effects/Beams/File"},
      {".xspring", {}, "Hooke does not read IBAMR's cross-structure springs"},
      {".rod", {}, "Hooke does not read IBAMR's rods"},
      {".director", {}, "Hooke does not read IBAMR's directors"},
      {".inst", {}, "Hooke does not read IBAMR's instrumentation"},
      {".source", {}, "Hooke does not read IBAMR's sources"}};
  const auto named = [&](const std::vector<const char*>& key) {
    const ParameterList* list = &scene;
    for (std::size_t k = 0; k + 1 < key.size(); ++k) {
      if (!list->isSublist(key[k])) return false;
      list = &list->sublist(key[k]);
    }
    return list->isType<std::string>(key.back()) && !list->get<std::string>(key.back()).empty();
  };
  for (const auto& kind : kKinds) {
    fs::path sibling = vertex;
    sibling.replace_extension(kind.extension);
    std::error_code error;
    if (!fs::is_regular_file(sibling, error) || (!kind.key.empty() && named(kind.key))) continue;
    const auto isSibling = [&](const std::string& input) {
      return fs::equivalent(input, sibling, error);
    };
    if (std::none_of(inputs.begin(), inputs.end(), isSibling))
      warnings.push_back(sibling.string() +
                         " lies next to the vertex file, as IBAMR files of one structure do, but "
                         "the scene does not read it: " +
                         kind.what);
  }
}

/// IBAMR's structure keys, in IBAMR's order (IBStandardInitializer: X = scale (X + shift)):
/// positions shifted, then positions and rest lengths scaled, then the uniform values (not
/// scaled) replace the springs' own.
void applyStructureKeys(const ParameterList& scene, const std::string& springFile, Network& network,
                        std::vector<std::string>& warnings) {
  const double scale = scene.get<double>("Length Scale Factor");
  const auto& shift = scene.get<Teuchos::Array<double>>("Position Shift");
  for (size_t i = 0; i < network.positions.size(); ++i)
    network.positions[i] = scale * (network.positions[i] + shift[i % 3]);
  for (double& restLength : network.restLength) restLength *= scale;
  if (const double stiffness = scene.get<double>("Uniform Spring Stiffness"); stiffness >= 0)
    std::fill(network.stiffness.begin(), network.stiffness.end(), stiffness);
  if (const double restLength = scene.get<double>("Uniform Spring Rest Length"); restLength >= 0)
    std::fill(network.restLength.begin(), network.restLength.end(), restLength);
  // IBAMR warns of it, once a file: a spring without stiffness is mostly a forgotten uniform
  // value (IBAMR's ex3 files hold 0 and its input file gives the stiffness).
  const auto zero = std::count(network.stiffness.begin(), network.stiffness.end(), 0.0);
  if (zero > 0 && !springFile.empty())
    warnings.push_back(
        springFile + ": " + std::to_string(zero) + " of " +
        std::to_string(network.stiffness.size()) + " springs " +
        (zero == 1 ? "has zero stiffness and exerts" : "have zero stiffness and exert") +
        " no force (IBAMR warns of it too); Scene/Uniform Spring Stiffness gives "
        "them one");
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

/// IBAMR's massive points (PenaltyIBMethod): a node of mass m on a zero-rest-length spring of
/// stiffness kappa to each structure node that has one, at the node's position and velocity.
/// They are appended, so the structure keeps its node and spring numbers.
void addMassivePoints(const ParameterList& scene, const std::string& directory, Network& network,
                      std::vector<std::string>& warnings) {
  const auto file = scene.get<std::string>("Massive Points File");
  const double uniformMass = scene.get<double>("Uniform Boundary Mass");
  const double uniformStiffness = scene.get<double>("Uniform Boundary Mass Stiffness");
  const std::int64_t n = network.numNodes();
  std::vector<double> mass(n, 0.0), stiffness(n, 0.0);
  if (!file.empty()) {
    const auto points = io::readMassivePointFile(resolve(directory, file), n, &warnings);
    for (size_t p = 0; p < points.nodes.size(); ++p) {
      mass[points.nodes[p]] = points.mass[p];
      stiffness[points.nodes[p]] = points.stiffness[p];
    }
  }
  if (uniformMass >= 0) std::fill(mass.begin(), mass.end(), uniformMass);
  if (uniformStiffness >= 0) std::fill(stiffness.begin(), stiffness.end(), uniformStiffness);
  std::int64_t loose = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    if (mass[i] == 0) continue;
    const std::int64_t point = network.numNodes();
    for (int a = 0; a < 3; ++a) {
      network.positions.push_back(network.positions[3 * i + a]);
      network.velocities.push_back(network.velocities[3 * i + a]);
    }
    network.masses.push_back(mass[i]);
    network.linkNodes.insert(network.linkNodes.end(), {i, point});
    network.stiffness.push_back(stiffness[i]);
    network.restLength.push_back(0.0);
    ++network.numMassivePoints;
    loose += stiffness[i] == 0;
  }
  if (loose > 0)
    warnings.push_back("Scene: " + std::to_string(loose) + " massive point" +
                       (loose == 1 ? " has" : "s have") +
                       " zero stiffness: tied to nothing, they move on their own");
}

/// A planar run (Dimension 2) reads x and y only, as IBAMR's 2-D reader does; what a third
/// column held is dropped, with a word when it was not 0.
void flatten(const std::string& scenePath, bool generated, Network& network,
             std::vector<std::string>& warnings) {
  network.dimension = 2;
  std::int64_t lifted = 0, moving = 0;
  for (std::int64_t k = 0; k < network.numNodes(); ++k) {
    lifted += network.positions[3 * k + 2] != 0;
    moving += network.velocities[3 * k + 2] != 0;
    network.positions[3 * k + 2] = 0;
    network.velocities[3 * k + 2] = 0;
  }
  // A file's third column is IBAMR's to ignore; a generator's z is the network's own shape.
  if (generated && lifted > 0)
    throw InputError::at(scenePath, 0,
                         "Scene/Generator builds " + std::to_string(lifted) + " of " +
                             std::to_string(network.numNodes()) +
                             " nodes off the plane z = 0, which a planar run (Scene/Dimension 2) "
                             "would pile onto it; give a network in the plane (a Chain or a "
                             "Cloth, or a Lattice with Nodes Z = 1)");
  if (lifted + moving > 0)
    warnings.push_back(scenePath + ": Scene/Dimension is 2: the z of " + std::to_string(lifted) +
                       " nodes and the z velocity of " + std::to_string(moving) +
                       " were not 0 and are ignored (z = 0, as IBAMR's 2-D runs read them)");
}

/// `warnings`: what the files hold that is allowed but often a mistake.
Network readNetwork(const ParameterList& scene, const std::string& directory,
                    const std::string& scenePath, bool hasGenerator,
                    std::vector<std::string>& warnings) {
  const auto vertexFile = scene.get<std::string>("Vertex File");
  const auto springFile = scene.get<std::string>("Spring File");
  Network network;
  if (hasGenerator) {
    if (!vertexFile.empty() || !springFile.empty())
      throw InputError::at(
          scenePath, 0, "Scene: give either a Generator sublist or Vertex/Spring Files, not both");
    network = io::generateNetwork(scene.sublist("Generator"));
  } else {
    if (vertexFile.empty())
      throw InputError::at(scenePath, 0,
                           "Scene: no nodes; give 'Vertex File' (and 'Spring File') or a "
                           "'Generator' sublist");
    network.positions = io::readVertexFile(resolve(directory, vertexFile), &warnings);
    const auto n = static_cast<std::int64_t>(network.positions.size() / 3);
    if (!springFile.empty()) {
      auto springs = io::readSpringFile(resolve(directory, springFile), n, &warnings);
      network.linkNodes = std::move(springs.nodes);
      network.stiffness = std::move(springs.stiffness);
      network.restLength = std::move(springs.restLength);
    }
  }
  const auto n = static_cast<std::int64_t>(network.positions.size() / 3);
  const auto massFile = scene.get<std::string>("Mass File");
  network.masses = massFile.empty() ? std::vector<double>(n, scene.get<double>("Node Mass"))
                                    : io::readMassFile(resolve(directory, massFile), n);
  const auto velocityFile = scene.get<std::string>("Velocity File");
  network.velocities = velocityFile.empty()
                           ? std::vector<double>(3 * n, 0.0)
                           : io::readVelocityFile(resolve(directory, velocityFile), n);
  applyStructureKeys(scene, springFile, network, warnings);
  if (scene.get<int>("Dimension") == 2) flatten(scenePath, hasGenerator, network, warnings);
  addMassivePoints(scene, directory, network, warnings);
  network.check(scenePath);
  return network;
}

/// Checks the keys, fills in every default and checks the values: the one path every scene,
/// from a file or from code, goes through.
void validate(ParameterList& params, const ParameterList& valid, const std::string& path,
              const XmlLocator& where) {
  checkKnownKeys(params, valid, "", where);
  // Teuchos fills defaults only into sublists that exist.
  for (const char* name : {"Scene", "Time Integration", "Nonlinear Solver", "Output", "Checkpoint"})
    params.sublist(name);
  params.sublist("Nonlinear Solver").sublist("NOX");
  if (params.isSublist("Scene") && params.sublist("Scene").isParameter("Mass File") &&
      params.sublist("Scene").isParameter("Node Mass"))
    throw InputError::at(path, where.line("Scene/Mass File"),
                         "Scene: give 'Node Mass' or 'Mass File', not both");
  // Teuchos fills in every sublist of the valid list; the scene's choice is what it named.
  std::set<std::string> namedEffects;
  if (params.isSublist("Scene") && params.sublist("Scene").isSublist("Effects")) {
    const auto& effects = params.sublist("Scene").sublist("Effects");
    for (auto it = effects.begin(); it != effects.end(); ++it)
      namedEffects.insert(effects.name(it));
  }
  const auto& time = params.sublist("Time Integration");
  if (time.isParameter("End Time") && time.isParameter("Number of Steps"))
    throw InputError::at(path, where.line("Time Integration/End Time"),
                         "Time Integration: give 'End Time' or 'Number of Steps', not both");
  const bool hasGenerator =
      params.isSublist("Scene") && params.sublist("Scene").isSublist("Generator");
  const bool adaptive = params.sublist("Time Integration").isSublist("Adaptive");
  checkFinite(params, "", where);
  try {
    params.validateParametersAndSetDefaults(valid);
  } catch (const std::exception& e) {
    throw validationError(path, where, e.what());
  }
  if (!hasGenerator) params.sublist("Scene").remove("Generator", false);
  if (!adaptive) params.sublist("Time Integration").remove("Adaptive", false);
  if (const auto& shift = params.sublist("Scene").get<Teuchos::Array<double>>("Position Shift");
      shift.size() != 3)
    throw InputError::at(
        path, where.line("Scene/Position Shift"),
        "'Scene/Position Shift' must have 3 components, not " + std::to_string(shift.size()));
  auto& effects = params.sublist("Scene").sublist("Effects");
  std::vector<std::string> unnamed;
  for (auto it = effects.begin(); it != effects.end(); ++it)
    if (!namedEffects.count(effects.name(it))) unnamed.push_back(effects.name(it));
  for (const auto& name : unnamed) effects.remove(name);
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

Scene makeScene(Network network, Teuchos::RCP<Teuchos::ParameterList> params) {
  Scene scene;
  scene.path = "(scene built in code)";
  scene.directory = ".";
  if (!params->isSublist("Linear Solver"))
    params->set("Linear Solver", *defaultLinearSolverParameters());
  validate(*params, *validSceneParameters(), scene.path, XmlLocator(scene.path, ""));
  network.check(scene.path);
  scene.params = params;
  scene.network = std::move(network);
  return scene;
}

Teuchos::RCP<ParameterList> readSceneParameters(const std::string& text, const std::string& path,
                                                const SceneOptions& options,
                                                const std::string& linearSolverText) {
  const XmlLocator where(path, text);
  const auto params = parseParameterXml(text, path);

  // Overrides of single solver keys refine the --linear-solver file's list, or Hooke's default
  // list, rather than replace it.
  if (!options.linearSolverFile.empty()) {
    const auto solver = parseParameterXml(linearSolverText, options.linearSolverFile);
    params->set("Linear Solver",
                solver->isSublist("Linear Solver") ? solver->sublist("Linear Solver") : *solver);
  } else if (!params->isSublist("Linear Solver")) {
    params->set("Linear Solver", *defaultLinearSolverParameters());
  }
  const auto valid = validSceneParameters();
  for (const auto& spec : options.overrides) {
    // The two ways to say how long a run is: an override of one replaces the file's other.
    auto& time = params->sublist("Time Integration");
    for (const auto& [given, other] :
         {std::pair{"End Time", "Number of Steps"}, std::pair{"Number of Steps", "End Time"}})
      if (spec.rfind(std::string("Time Integration/") + given + "=", 0) == 0)
        time.remove(other, false);
    applyOverride(*params, *valid, spec);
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
  scene.inputs = {path};
  if (!options.linearSolverFile.empty()) scene.inputs.push_back(options.linearSolverFile);
  collectFiles(params->sublist("Scene"), scene.directory, scene.inputs);

  // Generators are deterministic, so every rank builds its own copy; files are read once.
  const bool hasGenerator = params->sublist("Scene").isSublist("Generator");
  const std::size_t before = scene.warnings.size();
  if (hasGenerator) {
    everyRankOrThrow(comm, [&] {
      scene.network =
          readNetwork(params->sublist("Scene"), scene.directory, path, true, scene.warnings);
    });
    printWarnings(comm, scene.warnings, before);
  } else {
    onRootOrThrow(comm, [&] {
      scene.network =
          readNetwork(params->sublist("Scene"), scene.directory, path, false, scene.warnings);
      noteUnreadStructureFiles(
          params->sublist("Scene"),
          resolve(scene.directory, params->sublist("Scene").get<std::string>("Vertex File")),
          scene.inputs, scene.warnings);
    });
    printWarnings(comm, scene.warnings, before);
    auto& net = scene.network;
    broadcastVector(comm, net.positions);
    broadcastVector(comm, net.velocities);
    broadcastVector(comm, net.masses);
    broadcastVector(comm, net.linkNodes);
    broadcastVector(comm, net.stiffness);
    broadcastVector(comm, net.restLength);
    net.dimension = params->sublist("Scene").get<int>("Dimension");
    std::vector<std::int64_t> massivePoints{net.numMassivePoints};
    broadcastVector(comm, massivePoints);
    net.numMassivePoints = massivePoints.at(0);
  }
  return scene;
}

}  // namespace hooke

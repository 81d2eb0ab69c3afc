#include "hooke/io/parameter_text.hpp"

#include <Teuchos_StringInputSource.hpp>
#include <Teuchos_XMLParameterListReader.hpp>
#include <Teuchos_YamlParser_decl.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <set>
#include <sstream>

namespace hooke::io {

namespace {

using Teuchos::ParameterList;

/// Sublists nested deeper than any scene needs: the checks below and Teuchos's readers recurse,
/// and thousands of levels would overflow the stack.
constexpr int kMaxDepth = 64;

InputError tooDeep(const std::string& file, long line) {
  return InputError::at(file, line,
                        "sublists nested more than " + std::to_string(kMaxDepth) + " deep");
}

// ---------------------------------------------------------------------------------------------
// XML

/// The first line after line `after` (1-based) of `lines` naming `name`; 0 if none.
long nextXmlLine(const std::vector<std::string>& lines, long after, const std::string& name) {
  const std::string needle = "name=\"" + name + "\"";
  for (size_t i = static_cast<size_t>(std::max(after, 0L)); i < lines.size(); ++i)
    if (lines[i].find(needle) != std::string::npos) return static_cast<long>(i + 1);
  return 0;
}

/// Refuses, before anything recurses into it, an XML list nested deeper than kMaxDepth and a
/// key given twice in one list (Teuchos would keep the last without a word).
void checkXmlStructure(const Teuchos::XMLObject& xml, const KeyLocator& where,
                       const std::vector<std::string>& lines) {
  struct Level {
    const Teuchos::XMLObject* list;
    std::string path;
    int depth;
  };
  std::vector<Level> pending = {{&xml, "", 0}};
  while (!pending.empty()) {
    const Level level = pending.back();
    pending.pop_back();
    if (level.depth > kMaxDepth) throw tooDeep(where.file(), where.line(level.path));
    std::set<std::string> names;
    for (int i = 0; i < level.list->numChildren(); ++i) {
      const auto& child = level.list->getChild(i);
      if (!child.hasAttribute("name")) continue;
      const std::string& name = child.getAttribute("name");
      const std::string key = level.path + name;
      if (!names.insert(name).second) {
        const long first = where.line(key);
        throw InputError::at(
            where.file(), nextXmlLine(lines, first, name),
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
void checkXmlNumbers(const Teuchos::XMLObject& xml, const std::string& path,
                     const KeyLocator& where) {
  for (int i = 0; i < xml.numChildren(); ++i) {
    const auto& child = xml.getChild(i);
    if (!child.hasAttribute("name")) continue;
    const std::string key = path + child.getAttribute("name");
    if (child.getTag() == "ParameterList") {
      checkXmlNumbers(child, key + "/", where);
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
      if (!why.empty()) throw where.error(key, "'" + key + "' " + why, value);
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
        throw where.error(key, "'" + key + "': element " + std::to_string(index) + " " + why,
                          trimmed(item));
    }
  }
}

ParameterText parseXml(const std::string& text, const std::string& file) {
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
  ParameterText parsed{Teuchos::parameterList(), KeyLocator::xml(file, text), ""};
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  checkXmlStructure(xml, parsed.where, lines);
  checkXmlNumbers(xml, "", parsed.where);
  // As Teuchos::getParametersFromXmlString does it, so that messages name lists the same way.
  try {
    Teuchos::XMLParameterListReader reader;
    reader.setAllowsDuplicateSublists(false);
    parsed.params->setParameters(reader.toParameterList(xml));
  } catch (const std::exception& e) {
    throw invalid(e);
  }
  return parsed;
}

// ---------------------------------------------------------------------------------------------
// YAML

/// The keys of a YAML text read off its lines (block mappings, one key a line), with their
/// lines; what Teuchos's parser would silently make of a bad indentation is refused here.
struct YamlKeys {
  std::map<std::string, long> lines;
  /// Each key's value as written on its line (comments cut off), where it has one.
  std::map<std::string, std::string> values;
  std::string rootName;
};

/// `line` from `at` on, up to a comment (" #") outside quotes.
std::string withoutComment(const std::string& line, std::size_t at) {
  char quote = 0;
  for (std::size_t i = at; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (i == at || line[i - 1] == ' ')) {
      return line.substr(at, i - at);
    }
  }
  return line.substr(at);
}

/// The key a YAML line starts with at column `at` and where its value begins; empty when the
/// line holds no "key:" (a value's continuation, a sequence item).
std::pair<std::string, std::size_t> yamlKey(const std::string& line, std::size_t at) {
  if (line[at] == '"' || line[at] == '\'') {
    const auto close = line.find(line[at], at + 1);
    if (close == std::string::npos || close + 1 >= line.size() || line[close + 1] != ':')
      return {"", 0};
    return {line.substr(at + 1, close - at - 1), close + 2};
  }
  for (std::size_t i = at; i < line.size(); ++i) {
    if (line[i] == '#' && i > at && line[i - 1] == ' ') break;
    if (line[i] == ':' && (i + 1 == line.size() || line[i + 1] == ' '))
      return {trimmed(line.substr(at, i - at)), i + 1};
  }
  return {"", 0};
}

/// YAML's words for true and false, as Teuchos's reader takes them.
bool yamlBoolean(const std::string& word) {
  static const std::set<std::string> words = {"true", "false", "True", "False", "TRUE", "FALSE",
                                              "yes",  "no",    "Yes",  "No",    "YES",  "NO"};
  return words.count(word) > 0;
}

/// Refuses flow collections ({...}, [...]) nested deeper than kMaxDepth, which need no
/// indentation to nest, and an array that mixes numbers with true or false, which Teuchos's
/// reader makes an array of numbers (true is 0) wherever it is written, in a {...} too.
void checkFlowCollections(const std::string& text, const std::string& file) {
  int depth = 0;
  long line = 1;
  char quote = 0;
  std::size_t arrayStart = std::string::npos;  // the innermost '[' holding no other
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (quote) {
      if (c == quote || c == '\n') quote = 0;
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\n')) {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxDepth) throw tooDeep(file, line);
      arrayStart = c == '[' ? i : std::string::npos;
    } else if ((c == '}' || c == ']') && depth > 0) {
      --depth;
      if (c == ']' && arrayStart != std::string::npos) {
        const std::string array = text.substr(arrayStart, i - arrayStart + 1);
        std::stringstream items(array.substr(1, array.size() - 2));
        bool numbers = false, booleans = false;
        for (std::string item; std::getline(items, item, ',');) {
          numbers = numbers || numberProblem("double", item).empty();
          booleans = booleans || yamlBoolean(trimmed(item));
        }
        if (numbers && booleans)
          throw InputError::at(file, line,
                               "an array of numbers and true or false: Teuchos's YAML reader "
                               "would read true as 0",
                               array);
      }
      arrayStart = std::string::npos;
    }
  }
}

YamlKeys scanYaml(const std::string& text, const std::string& file) {
  if (const auto first = text.find_first_not_of(" \t\r\n");
      first != std::string::npos && text[first] == '<')
    throw InputError::at(file, 1,
                         "this looks like XML, but the file's name says YAML (.yaml, .yml); "
                         "name an XML scene .xml");
  checkFlowCollections(text, file);
  struct Level {
    long indent;
    std::string path;  // "" for the root and the one top-level key
    long childIndent;  // -1 until its first key
    long line;
  };
  YamlKeys keys;
  std::vector<Level> open = {{-1, "", -1, 0}};
  // Inside a block text (key: |): its key's indentation, the text's (its first line's), and
  // the key's line.
  long blockKey = -1, blockText = -1, blockLine = 0;
  std::istringstream in(text);
  long number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos) continue;
    const long indent = static_cast<long>(line.find_first_not_of(' '));
    if (blockKey >= 0) {
      if (blockText < 0 && indent > blockKey) blockText = indent;
      if (blockText > blockKey && indent >= blockText) continue;
      // YAML ends the text at a line indented less than its first, which must then be a key
      // of a list the text's key is in: Teuchos would read it into the text.
      if (indent > blockKey)
        throw InputError::at(file, number,
                             "indented less than the text above it (from line " +
                                 std::to_string(blockLine + 1) +
                                 ") and more than its key: a key here must line up with the "
                                 "keys of a list");
      blockKey = blockText = -1;
    }
    if (line.find('\t') < first)
      throw InputError::at(file, number, "a tab in the indentation: YAML indents with spaces");
    const char c = line[first];
    if (c == '#') continue;
    if (first == 0 && (c == '%' || line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0))
      continue;
    if (c == '-' && (first + 1 == line.size() || line[first + 1] == ' '))
      throw InputError::at(file, number,
                           "a '- item' list: write an array on its key's line, as [1, 2, 3]");
    const auto [key, valueAt] = yamlKey(line, first);
    if (c == '"' && key.find('\\') != std::string::npos)
      throw InputError::at(file, number,
                           "the key holds an escape, which Teuchos's YAML reader does not decode "
                           "in double quotes; write the characters themselves",
                           key);
    if (key.empty() && valueAt == 0)
      throw InputError::at(file, number,
                           "expected 'key: value' or 'key:' (after a space, '#' starts a "
                           "comment; quote a key or value that holds one)",
                           trimmed(line));
    const std::string value = trimmed(withoutComment(line, valueAt));
    if (!value.empty() && value[0] == '>')
      throw InputError::at(file, number,
                           "a folded text ('>'): Teuchos's YAML reader joins its lines without "
                           "the space YAML puts between them; use '|' or a quoted text");
    if (!value.empty() && value[0] == '|') {
      blockKey = indent;
      blockLine = number;
    }
    if (value.find('[') != std::string::npos && value.find_first_not_of(" []") == std::string::npos)
      throw InputError::at(file, number,
                           "an empty array: Teuchos's YAML reader takes an array's type from its "
                           "elements; leave the key out (its default is empty)",
                           value);

    while (open.back().indent >= indent) open.pop_back();
    Level& parent = open.back();
    if (parent.childIndent < 0) {
      parent.childIndent = indent;
    } else if (parent.childIndent != indent) {
      const std::string of = parent.path.empty()
                                 ? (open.size() == 1 ? "the top level" : "'" + keys.rootName + "'")
                                 : "'" + parent.path + "'";
      throw InputError::at(file, number,
                           "'" + key + "' is indented by " + std::to_string(indent) +
                               " spaces, the other keys of " + of + " (line " +
                               std::to_string(parent.line) + ") by " +
                               std::to_string(parent.childIndent) +
                               ": YAML reads which list a key belongs to from its indentation");
    }
    if (open.size() > static_cast<std::size_t>(kMaxDepth) + 1) throw tooDeep(file, number);
    if (open.size() == 1) {
      // Teuchos takes the one top-level key as the name of the whole list.
      if (!keys.rootName.empty())
        throw InputError::at(file, number,
                             "a second top-level key '" + key + "' after '" + keys.rootName +
                                 "': a YAML parameter file holds its lists under one top-level "
                                 "key (Hooke:)");
      if (!value.empty() && value != "{}")
        throw InputError::at(
            file, number,
            "the top-level key '" + key + "' holds the lists, indented below it, not a value",
            value);
      keys.rootName = key;
      open.push_back({indent, "", -1, number});
      continue;
    }
    const std::string path = parent.path.empty() ? key : parent.path + "/" + key;
    const auto [given, added] = keys.lines.emplace(path, number);
    if (!added)
      throw InputError::at(file, number,
                           "'" + path + "' is given twice (first on line " +
                               std::to_string(given->second) + "); give it once");
    if (!value.empty()) keys.values[path] = value;
    open.push_back({indent, path, -1, number});
  }
  return keys;
}

/// A plain or quoted YAML scalar as YAML reads it; `why` says why Teuchos's reader would not
/// read it so ("" when it does).
std::string yamlText(const std::string& written, std::string& why) {
  why.clear();
  if (written.size() >= 2 && written.front() == '\'' && written.back() == '\'') {
    std::string text;
    for (std::size_t i = 1; i + 1 < written.size(); ++i) {
      text += written[i];
      if (written[i] == '\'' && written[i + 1] == '\'') ++i;
    }
    return text;
  }
  if (written.size() >= 2 && written.front() == '"' && written.back() == '"') {
    if (written.find('\\') != std::string::npos)
      why =
          "holds an escape (\\t, \\n, \\x41, ...), which Teuchos's YAML reader does not "
          "decode in double quotes; write the characters themselves, or use single quotes";
    return written.substr(1, written.size() - 2);
  }
  if (written.front() == '!')
    why = "has a YAML tag (!!str, ...), which Teuchos's YAML reader ignores; quote a text";
  if (written.front() == '&' || written.front() == '*')
    why = "is an anchor or an alias, which Teuchos's YAML reader does not read";
  return written;
}

/// Each value Teuchos read, checked against the text of its line: Teuchos's reader cuts a
/// plain value at '#' ("run#1.txt" is "run", "0.05#x" is 0.05) and reads true in an array of
/// numbers as 0.
void checkYamlValues(const ParameterList& params, const YamlKeys& keys, const KeyLocator& where) {
  for (const auto& value : keys.values) {
    // Named, not bound: a lambda below captures them, which C++17 allows of variables only.
    const std::string& path = value.first;
    const std::string& written = value.second;
    const ParameterList* list = &params;
    std::stringstream parts(path);
    std::vector<std::string> names;
    for (std::string part; std::getline(parts, part, '/');) names.push_back(part);
    for (std::size_t i = 0; list && i + 1 < names.size(); ++i)
      list = list->isSublist(names[i]) ? &list->sublist(names[i]) : nullptr;
    // Block texts (|) Teuchos reads as YAML does.
    if (!list || !list->isParameter(names.back()) || list->isSublist(names.back()) ||
        written.front() == '|')
      continue;
    const auto& entry = list->getEntry(names.back());
    const auto refuse = [&](const std::string& why) {
      return where.error(path, "'" + path + "' " + why, written);
    };
    std::string why;
    if (entry.isType<double>() || entry.isType<int>() || entry.isType<long long>()) {
      const std::string type = entry.isType<double>() ? "double"
                               : entry.isType<int>()  ? "int"
                                                      : "long long";
      const std::string text = yamlText(written, why);
      if (why.empty()) why = numberProblem(type, text);
      if (!why.empty()) throw refuse(why);
    } else if (entry.isType<std::string>()) {
      const std::string text = yamlText(written, why);
      if (!why.empty()) throw refuse(why);
      const auto& read = Teuchos::getValue<std::string>(entry);
      if (text != read)
        throw refuse("would be read as '" + read +
                     "' by Teuchos's YAML reader (it takes '#' for a comment); quote it");
    } else if (entry.isType<Teuchos::Array<int>>() || entry.isType<Teuchos::Array<double>>()) {
      const std::string type = entry.isType<Teuchos::Array<int>>() ? "int" : "double";
      if (written.front() != '[' || written.back() != ']' ||
          written.find_first_of("[]{}", 1) < written.size() - 1)
        throw refuse("must be one array of numbers, as [1, 2, 3]");
      std::stringstream items(written.substr(1, written.size() - 2));
      int index = 0;
      for (std::string item; std::getline(items, item, ','); ++index) {
        // Not a number at all, or (Teuchos having read all integers) not an integer.
        why = numberProblem("double", item);
        if (why.empty()) why = numberProblem(type, item);
        if (!why.empty())
          throw where.error(path, "'" + path + "': element " + std::to_string(index) + " " + why,
                            trimmed(item));
      }
    }
  }
}

/// Teuchos's XML reader names a sublist by its path from the root ("ANONYMOUS->Scene"), which
/// validation messages quote; its YAML reader by its own name only.
void nameByPath(ParameterList& list, const std::string& name) {
  list.setName(name);
  for (auto it = list.begin(); it != list.end(); ++it)
    if (list.isSublist(list.name(it)))
      nameByPath(list.sublist(list.name(it)), name + "->" + list.name(it));
}

ParameterText parseYaml(const std::string& text, const std::string& file) {
  YamlKeys keys = scanYaml(text, file);
  if (keys.rootName.empty())
    throw InputError::at(file, 1,
                         "no key: a YAML parameter file holds its lists under one top-level key "
                         "(Hooke:)");
  ParameterText parsed{Teuchos::null, KeyLocator::yaml(file, keys.lines, keys.values),
                       keys.rootName};
  // Teuchos's reader keeps a CR of a CRLF line inside block texts.
  std::string lf = text;
  for (std::size_t at; (at = lf.find("\r\n")) != std::string::npos;) lf.erase(at, 1);
  try {
    parsed.params = Teuchos::YAMLParameterList::parseYamlText(lf, file);
  } catch (const std::exception& e) {
    // "error: Parser failure at line L column C of FILE", the line quoted with a caret under
    // the column (when it is not blank), the reason, then the parser's state.
    const std::string what = e.what();
    std::smatch m;
    static const std::regex atLine(R"(at line (\d+) column (\d+))");
    if (!std::regex_search(what, m, atLine))
      throw InputError::at(file, 0,
                           "not a valid Teuchos YAML parameter list: " + trilinosReason(what));
    long line = std::stol(m[1].str());
    // A key given twice in one {...}: Teuchos says so from inside its reader.
    static const std::regex twice(R"re(Parameter "([^"]*)" already exists)re");
    std::smatch again;
    if (std::regex_search(what, again, twice))
      throw InputError::at(file, std::stol(m[1].str()),
                           "'" + again[1].str() + "' is given twice in one list; give it once");
    std::vector<std::string> parts;
    std::istringstream lines(what);
    for (std::string part; std::getline(lines, part);) parts.push_back(part);
    std::size_t from = 1;
    for (std::size_t i = 1; i < parts.size(); ++i)
      if (trimmed(parts[i]) == "^") from = i + 1;
    std::string reason;
    for (std::size_t i = from; i < parts.size(); ++i) {
      const std::string part = trimmed(parts[i]);
      if (part.rfind("Lexer text", 0) == 0 || part.rfind("Parser was in", 0) == 0) break;
      if (!part.empty()) reason += (reason.empty() ? "" : " ") + part;
    }
    // The parser fails at the first column of the line after a construct it cannot close.
    std::string where = "column " + m[2].str();
    if (m[2].str() == "1" && line > 1) {
      --line;
      where = "at the end of the line";
    }
    throw InputError::at(file, line,
                         "not a valid Teuchos YAML parameter list: " + where + ": " + reason);
  }
  checkYamlValues(*parsed.params, keys, parsed.where);
  nameByPath(*parsed.params, "ANONYMOUS");
  return parsed;
}

/// A double as YAML writes it so that it reads back as a double: the shortest text that
/// round-trips, with a point when it would otherwise read as an integer.
std::string yamlDouble(double value) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  std::string text(buffer, end);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

std::string yamlString(const std::string& text) {
  if (!text.empty() && !Teuchos::YAMLParameterList::stringNeedsQuotes(text) &&
      numberProblem("double", text) != "" && text != "true" && text != "false")
    return text;
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("''") : std::string(1, c);
  return quoted + "'";
}

template <class T, class Format>
std::string yamlArray(const Teuchos::Array<T>& array, Format format) {
  std::string text = "[";
  for (Teuchos_Ordinal i = 0; i < array.size(); ++i) text += (i ? ", " : "") + format(array[i]);
  return text + "]";
}

void writeYamlList(const ParameterList& list, std::ostream& out, int indent,
                   const std::string& path) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    const auto& entry = list.entry(it);
    // The documentation as comment lines of at most kWidth characters.
    constexpr std::size_t kWidth = 100;
    std::istringstream words(entry.docString());
    std::string comment;
    for (std::string word; words >> word;) {
      if (!comment.empty() && pad.size() + 2 + comment.size() + 1 + word.size() > kWidth) {
        out << pad << "# " << comment << '\n';
        comment.clear();
      }
      comment += (comment.empty() ? "" : " ") + word;
    }
    if (!comment.empty()) out << pad << "# " << comment << '\n';
    const std::string key = pad + yamlString(name) + ":";
    if (entry.isList()) {
      const auto& sublist = list.sublist(name);
      if (sublist.numParams() == 0) {
        out << key << " {}\n";
      } else {
        out << key << '\n';
        writeYamlList(sublist, out, indent + 2, path + name + "/");
      }
      continue;
    }
    const auto& any = entry.getAny(false);
    std::string value;
    if (entry.isType<bool>()) {
      value = Teuchos::any_cast<bool>(any) ? "true" : "false";
    } else if (entry.isType<int>()) {
      value = std::to_string(Teuchos::any_cast<int>(any));
    } else if (entry.isType<long long>()) {
      value = std::to_string(Teuchos::any_cast<long long>(any));
    } else if (entry.isType<double>()) {
      value = yamlDouble(Teuchos::any_cast<double>(any));
    } else if (entry.isType<std::string>()) {
      value = yamlString(Teuchos::any_cast<std::string>(any));
    } else if (entry.isType<Teuchos::Array<double>>()) {
      value = yamlArray(Teuchos::any_cast<Teuchos::Array<double>>(any), yamlDouble);
    } else if (entry.isType<Teuchos::Array<int>>()) {
      value = yamlArray(Teuchos::any_cast<Teuchos::Array<int>>(any),
                        [](int v) { return std::to_string(v); });
    } else if (entry.isType<Teuchos::Array<std::string>>()) {
      value = yamlArray(Teuchos::any_cast<Teuchos::Array<std::string>>(any), yamlString);
    } else {
      throw std::logic_error("writeYaml: '" + path + name + "' has a type YAML cannot write, " +
                             any.typeName());
    }
    // Teuchos's YAML infers an array's type from its elements, so it has none when empty.
    if (value == "[]")
      out << pad << "# " << yamlString(name) << ": []  (empty; leave the key out)\n";
    else
      out << key << ' ' << value << '\n';
  }
}

}  // namespace

KeyLocator KeyLocator::xml(std::string file, const std::string& text) {
  KeyLocator where(std::move(file));
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) where.xmlLines_.push_back(line);
  return where;
}

KeyLocator KeyLocator::yaml(std::string file, std::map<std::string, long> lines,
                            std::map<std::string, std::string> values) {
  KeyLocator where(std::move(file));
  where.yaml_ = true;
  where.yamlLines_ = std::move(lines);
  where.yamlValues_ = std::move(values);
  return where;
}

long KeyLocator::line(const std::string& path) const {
  if (yaml_) {
    const auto found = yamlLines_.find(path);
    return found == yamlLines_.end() ? 0 : found->second;
  }
  // XML: the first mention of each part of the path after its parent sublist's; a scene may
  // write several parameters on one line.
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '/');)
    if (!part.empty()) parts.push_back(part);
  size_t from = 0, column = 0;
  long found = 0;
  for (const auto& part : parts) {
    const std::string needle = "name=\"" + part + "\"";
    found = 0;
    for (size_t i = from; i < xmlLines_.size(); ++i, column = 0) {
      const auto at = xmlLines_[i].find(needle, column);
      if (at == std::string::npos) continue;
      found = static_cast<long>(i + 1);
      from = i;
      column = at + needle.size();
      break;
    }
    if (!found) return 0;
  }
  return found;
}

InputError KeyLocator::error(const std::string& key, const std::string& message,
                             const std::string& text) const {
  // The key itself, or a sublist the command line made.
  for (const auto& [given, spec] : overrides_)
    if (given == key || given.rfind(key + "/", 0) == 0)
      return InputError::at(file_ + ": --set '" + spec + "'", 0, message, text);
  // Teuchos's rendering of a YAML value (1 for true, {1.00000000000000000e+00} for [1]) is
  // replaced by what the file says, unless the text is a part of it (an array's element).
  const auto written = yamlValues_.find(key);
  const std::string& found = written == yamlValues_.end() || text.empty() ||
                                     written->second.find(text) != std::string::npos
                                 ? text
                                 : written->second;
  long at = line(key);
  for (auto parent = key.rfind('/'); at == 0 && parent != std::string::npos && parent > 0;
       parent = key.rfind('/', parent - 1))
    at = line(key.substr(0, parent));
  return InputError::at(file_, at, message, found);
}

bool isYamlPath(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".yaml" || extension == ".yml";
}

ParameterText parseParameterText(const std::string& text, const std::string& file) {
  return isYamlPath(file) ? parseYaml(text, file) : parseXml(text, file);
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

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

void writeYaml(const ParameterList& list, std::ostream& out, const std::string& rootName) {
  out << "%YAML 1.1\n---\n" << yamlString(rootName) << ":\n";
  writeYamlList(list, out, 2, "");
  out << "...\n";
}

}  // namespace hooke::io

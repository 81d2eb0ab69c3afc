#pragma once
// Parameter files, XML or YAML, read strictly and with the line of every key kept, so that
// every later error (an unknown key, a wrong type, a value out of range) can name the file, the
// line and the value. Teuchos alone reads "0.01abc" as 0.01, keeps the last of a key given twice
// and, in YAML, drops a key indented by one space too few, all without a word.

#include "hooke/core/error.hpp"

#include <Teuchos_ParameterList.hpp>

#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace hooke::io {

/// Where the keys ("Sublist/Key" paths) of one parameter file were written, and which of them
/// the command line's --set replaced.
class KeyLocator {
 public:
  /// No file: errors name only the key (a scene built in code; from Python, whose integers
  /// `infersTypes` as YAML's).
  explicit KeyLocator(std::string file, bool infersTypes = false)
      : file_(std::move(file)), yaml_(infersTypes) {}
  /// An XML file: a key's line is found in `text` by its name, after its parent sublist's.
  static KeyLocator xml(std::string file, const std::string& text);
  /// A YAML file, whose keys' lines and values (as written) the reader recorded.
  static KeyLocator yaml(std::string file, std::map<std::string, long> lines,
                         std::map<std::string, std::string> values);

  /// The line of `path`; 0 when the file does not give it.
  long line(const std::string& path) const;
  const std::string& file() const { return file_; }
  /// YAML reads a value's type off the value: `1` is an int where a double may belong.
  bool infersTypes() const { return yaml_; }

  /// `key`'s value comes from the command line's --set `spec`, not from the file.
  void overridden(const std::string& key, const std::string& spec) { overrides_[key] = spec; }

  /// An error in `key`'s value, where it was given: "file:line: message (found: 'text')", or
  /// "file: --set 'spec': ..." for a value the command line gave. A key the file does not give
  /// (a required one) is pointed at by its nearest enclosing sublist. A YAML value is quoted as
  /// written, not as Teuchos read it.
  InputError error(const std::string& key, const std::string& message,
                   const std::string& text = std::string()) const;

 private:
  std::string file_;
  bool yaml_ = false;
  std::vector<std::string> xmlLines_;
  std::map<std::string, long> yamlLines_;
  std::map<std::string, std::string> yamlValues_;
  std::map<std::string, std::string> overrides_;
};

/// A parameter list and where its keys were written.
struct ParameterText {
  Teuchos::RCP<Teuchos::ParameterList> params;
  KeyLocator where;
  /// YAML only: the one top-level key, which Teuchos takes as the whole list's name.
  std::string rootName;
};

/// True when `path` names a YAML file (.yaml or .yml); any other is read as XML.
bool isYamlPath(const std::string& path);

/// The parameter list in `text`, XML or YAML as `file`'s extension says (`file` names it in
/// messages). Every number is read strictly, a key given twice, a tab or an inconsistent
/// indentation (YAML) and nesting deeper than any scene needs are refused: each with an
/// InputError naming the file and the line.
ParameterText parseParameterText(const std::string& text, const std::string& file);

/// Why `text` is not one number of the Teuchos XML `type` ("double", "int", "long long"); ""
/// if it is, or if `type` is not a number type.
std::string numberProblem(const std::string& type, const std::string& text);

/// `text` without the white space around it.
std::string trimmed(const std::string& text);

/// `list` as a YAML parameter file that parseParameterText reads back to the same list, each
/// key's documentation a comment above it. An empty array, which Teuchos's YAML cannot write,
/// is written commented out.
void writeYaml(const Teuchos::ParameterList& list, std::ostream& out,
               const std::string& rootName = "Hooke");

}  // namespace hooke::io

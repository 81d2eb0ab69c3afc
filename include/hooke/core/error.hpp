#pragma once
// The errors Hooke reports to its users. Each names where the problem is (file and line, or the
// parameter's path) and the offending value, so a user can fix the input without reading code.

#include <stdexcept>
#include <string>
#include <utility>

namespace hooke {

/// A problem with the user's input: a scene, a data file or a command-line option.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

  /// "file:line: message (found: 'text')", the text cut to 80 characters; line <= 0: no line.
  static InputError at(const std::string& file, long line, const std::string& message,
                       const std::string& text = std::string());
};

/// A Trilinos exception's message in a user's words: without the source location, the throw
/// test and the throw count it opens or ends with, without the dump of every valid parameter,
/// on one line.
std::string trilinosReason(const std::string& message);

/// A number as a message quotes it: `digits` significant digits, the shortest form.
std::string messageNumber(double value, int digits = 6);

/// A failure of the numerical solution (Newton did not converge, a linear solve broke down...).
class SolverError : public std::runtime_error {
 public:
  explicit SolverError(const std::string& message) : std::runtime_error(message) {}
};

/// An output or checkpoint that could not be written while the run went on (a full disk, a
/// folder removed under the run). Outputs written before it stay as they were.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

/// A run stopped by SIGINT or SIGTERM (core/interrupt.hpp) after a whole step, once it had
/// written a checkpoint of that step and its outputs.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(const std::string& message, int signal, std::string checkpoint)
      : std::runtime_error(message), signal_(signal), checkpoint_(std::move(checkpoint)) {}
  int signal() const { return signal_; }
  /// The checkpoint to continue from (hooke scene.xml --restart it).
  const std::string& checkpoint() const { return checkpoint_; }

 private:
  int signal_;
  std::string checkpoint_;
};

}  // namespace hooke

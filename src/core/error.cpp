#include "hooke/core/error.hpp"

#include <cstddef>
#include <iomanip>
#include <sstream>

namespace hooke {

namespace {

// Enough to recognise the offending text; a whole runaway line would bury the message.
constexpr std::size_t kMaxQuotedText = 80;

}  // namespace

InputError InputError::at(const std::string& file, long line, const std::string& message,
                          const std::string& text) {
  std::string what = file;
  if (line > 0) {
    what += ':';
    what += std::to_string(line);
  }
  what += ": ";
  what += message;
  if (!text.empty()) {
    what += " (found: '";
    what.append(text, 0, kMaxQuotedText);
    what += "')";
  }
  return InputError(what);
}

std::string messageNumber(double value, int digits) {
  std::ostringstream text;
  text << std::setprecision(digits) << value;
  return text.str();
}

std::string trilinosReason(const std::string& message) {
  std::string reason = message;
  const auto test = reason.rfind("Throw test that evaluated to true:");
  if (test != std::string::npos) {
    const auto end = reason.find('\n', test);
    reason = end == std::string::npos ? std::string() : reason.substr(end + 1);
  }
  for (const char* tail : {"The valid parameters and types are:", "Throw number ="}) {
    const auto at = reason.find(tail);
    if (at != std::string::npos) reason.erase(at);
  }
  std::string line;
  for (char c : reason) line += (c == '\n' ? ' ' : c);
  while (line.find("  ") != std::string::npos) line.replace(line.find("  "), 2, " ");
  const auto first = line.find_first_not_of(' ');
  if (first == std::string::npos) return message;
  line = line.substr(first, line.find_last_not_of(' ') - first + 1);
  if (line.rfind("Error - ", 0) == 0) line.erase(0, 8);
  return line;
}

}  // namespace hooke

#include "hooke/core/error.hpp"

#include <cstddef>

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

}  // namespace hooke

#include "hooke/output/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace hooke::output {
namespace {

[[noreturn]] void misuse(const std::string& what) { throw std::logic_error("JsonWriter: " + what); }

// std::to_chars ignores the global locale, which could otherwise turn the decimal point into a
// comma.
template <class T, class... Format>
void writeNumber(std::ostream& out, T v, Format... format) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v, format...);
  out.write(buffer, result.ptr - buffer);
}

}  // namespace

JsonWriter::JsonWriter(std::ostream& out, bool compact)
    : out_(out), rootWritten_(false), compact_(compact) {}

JsonWriter& JsonWriter::beginObject() {
  beforeValue(true);
  out_ << '{';
  scopes_.push_back({true, 0, false, false});
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  end(true);
  return *this;
}

JsonWriter& JsonWriter::beginArray() {
  beforeValue(true);
  out_ << '[';
  scopes_.push_back({false, 0, false, false});
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  end(false);
  return *this;
}

JsonWriter& JsonWriter::key(const std::string& k) {
  if (scopes_.empty() || !scopes_.back().isObject) {
    misuse("key \"" + k + "\" outside an object");
  }
  Scope& scope = scopes_.back();
  if (scope.keyPending) {
    misuse("key \"" + k + "\" follows a key without a value");
  }
  if (scope.count > 0) {
    out_ << ',';
  }
  newline(scopes_.size());
  writeString(k);
  out_ << ": ";
  scope.keyPending = true;
  ++scope.count;
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  if (!std::isfinite(v)) {
    return null();
  }
  beforeValue(false);
  writeNumber(out_, v, std::chars_format::general, 17);
  afterValue();
  return *this;
}

JsonWriter& JsonWriter::value(long long v) {
  beforeValue(false);
  writeNumber(out_, v);
  afterValue();
  return *this;
}

JsonWriter& JsonWriter::value(long v) { return value(static_cast<long long>(v)); }

JsonWriter& JsonWriter::value(int v) { return value(static_cast<long long>(v)); }

JsonWriter& JsonWriter::value(std::size_t v) {
  beforeValue(false);
  writeNumber(out_, v);
  afterValue();
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  beforeValue(false);
  out_ << (v ? "true" : "false");
  afterValue();
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& v) {
  beforeValue(false);
  writeString(v);
  afterValue();
  return *this;
}

JsonWriter& JsonWriter::value(const char* v) {
  if (v == nullptr) {
    misuse("null string pointer");
  }
  return value(std::string(v));
}

JsonWriter& JsonWriter::null() {
  beforeValue(false);
  out_ << "null";
  afterValue();
  return *this;
}

JsonWriter& JsonWriter::raw(const std::string& json) {
  beforeValue(true);
  out_ << json.substr(0, json.find_last_not_of(" \r\n") + 1);
  afterValue();
  return *this;
}

void JsonWriter::beforeValue(bool isContainer) {
  if (scopes_.empty()) {
    if (rootWritten_) {
      misuse("a second top-level value");
    }
    return;
  }
  Scope& scope = scopes_.back();
  if (scope.isObject) {
    if (!scope.keyPending) {
      misuse("value without a key inside an object");
    }
    scope.keyPending = false;
    return;
  }
  if (scope.count > 0) {
    out_ << ',';
  }
  scope.multiline = scope.multiline || isContainer;
  if (scope.multiline) {
    newline(scopes_.size());
  } else if (scope.count > 0) {
    out_ << ' ';
  }
  ++scope.count;
}

void JsonWriter::afterValue() {
  if (scopes_.empty()) {
    rootWritten_ = true;
    // Files end with a newline, as text tools expect.
    out_ << '\n';
  }
}

void JsonWriter::end(bool isObject) {
  const char* const kind = isObject ? "object" : "array";
  if (scopes_.empty() || scopes_.back().isObject != isObject) {
    misuse(std::string("end of an ") + kind + " that is not open");
  }
  if (scopes_.back().keyPending) {
    misuse("end of an object after a key without a value");
  }
  const Scope scope = scopes_.back();
  scopes_.pop_back();
  if (isObject ? scope.count > 0 : scope.multiline) {
    newline(scopes_.size());
  }
  out_ << (isObject ? '}' : ']');
  afterValue();
}

void JsonWriter::newline(std::size_t depth) {
  if (compact_) return;
  out_ << '\n';
  for (std::size_t i = 0; i < depth; ++i) {
    out_ << "  ";
  }
}

void JsonWriter::writeString(const std::string& s) {
  static const char kHex[] = "0123456789abcdef";
  out_ << '"';
  for (const char c : s) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out_ << '\\' << c;
    } else if (byte < 0x20) {
      out_ << "\\u00" << kHex[byte >> 4] << kHex[byte & 0xF];
    } else {
      // Bytes of multi-byte UTF-8 sequences pass through: JSON text is UTF-8.
      out_ << c;
    }
  }
  out_ << '"';
}

}  // namespace hooke::output

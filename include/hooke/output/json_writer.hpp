#pragma once
// A streaming JSON writer for Hooke's summaries and per-step logs: values go straight to the
// stream, so large histories are never held twice in memory.
//
// Output is indented by two spaces, one member per line, while arrays of scalars stay on one
// line so that per-step arrays remain readable. Misuse (a value without a key inside an object,
// an unbalanced end, a second top-level value) throws std::logic_error before anything is
// written, so the text written so far is always a prefix of valid JSON.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace hooke::output {

class JsonWriter {
 public:
  /// `compact`: no line breaks or indentation inside the value, one value a line (JSON Lines).
  explicit JsonWriter(std::ostream& out, bool compact = false);

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();

  /// Names the next value; only inside an object.
  JsonWriter& key(const std::string& k);

  /// 17 significant digits, enough to read back the same double; NaN and infinities, which
  /// JSON cannot express, are written as null.
  JsonWriter& value(double v);
  JsonWriter& value(long long v);
  /// std::int64_t is long on LP64 platforms, which would otherwise be ambiguous.
  JsonWriter& value(long v);
  JsonWriter& value(int v);
  JsonWriter& value(std::size_t v);
  JsonWriter& value(bool v);
  JsonWriter& value(const std::string& v);
  /// Keeps string literals from converting to bool.
  JsonWriter& value(const char* v);
  JsonWriter& null();
  /// A value already written as JSON (a record of a JSON Lines file), copied as it is.
  JsonWriter& raw(const std::string& json);

  template <class T>
  JsonWriter& field(const std::string& k, const T& v) {
    return key(k).value(v);
  }

  /// `k` and the array of `v`'s elements.
  template <class T>
  JsonWriter& array(const std::string& k, const std::vector<T>& v) {
    key(k).beginArray();
    for (const T& x : v) {
      value(x);
    }
    return endArray();
  }

 private:
  struct Scope {
    bool isObject;
    std::size_t count;
    // Set once the scope holds a key awaiting its value (objects only).
    bool keyPending;
    // Set once an array holds an object or array, which puts its elements on separate lines.
    bool multiline;
  };

  void beforeValue(bool isContainer);
  void afterValue();
  void end(bool isObject);
  void newline(std::size_t depth);
  void writeString(const std::string& s);

  std::ostream& out_;
  std::vector<Scope> scopes_;
  bool rootWritten_;
  bool compact_;
};

}  // namespace hooke::output

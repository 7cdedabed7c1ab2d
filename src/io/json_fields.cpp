#include "io/json_fields.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace stsopt::io {

bool Fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string Index(const std::string& path, size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string Describe(const std::string& path) { return path.empty() ? "top level" : path; }

namespace {

// "line L, column C" (both from 1, column in bytes) of the byte at `offset` in `text`.
std::string LineColumn(const std::string& text, size_t offset) {
  offset = std::min(offset, text.size());
  size_t line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(offset - line_start + 1);
}

// nlohmann's message without its "[json.exception...] parse error at ...: " prefix, whose line
// and column count differently from ours (a newline is reported as column 0 of the next line).
std::string ParseErrorReason(const std::string& what) {
  const size_t column = what.find(", column ");
  if (column != std::string::npos) {
    const size_t colon = what.find(": ", column);
    if (colon != std::string::npos) return what.substr(colon + 2);
  }
  const size_t bracket = what.find("] ");
  return bracket == std::string::npos ? what : what.substr(bracket + 2);
}

// Builds the document as nlohmann's own parser does, but keeps track of where in it the parser
// is. That lets a number overflowing a double (which nlohmann rejects without saying where) be
// reported by its field, and catches duplicate fields, which nlohmann would silently resolve to
// the last one.
class DocumentBuilder : public Json::json_sax_t {
 public:
  explicit DocumentBuilder(const std::string& text) : text_(text) {}

  Json& document() { return document_; }
  const std::string& error() const { return error_; }

  bool null() override { return Add(Json(nullptr)); }
  bool boolean(bool value) override { return Add(Json(value)); }
  bool number_integer(number_integer_t value) override { return Add(Json(value)); }
  bool number_unsigned(number_unsigned_t value) override { return Add(Json(value)); }
  bool number_float(number_float_t value, const string_t&) override { return Add(Json(value)); }
  bool string(string_t& value) override { return Add(Json(std::move(value))); }
  bool binary(binary_t& value) override { return Add(Json::binary(std::move(value))); }

  bool start_object(std::size_t) override { return Open(Json::object()); }
  bool key(string_t& key) override {
    OpenContainer& top = open_.back();
    if (top.value->contains(key)) {
      return Fail(&error_, Join(PathOfTop(), key) + ": duplicate field");
    }
    top.key = key;
    return true;
  }
  bool end_object() override { return Close(); }
  bool start_array(std::size_t) override { return Open(Json::array()); }
  bool end_array() override { return Close(); }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const Json::exception& exception) override {
    constexpr int kNumberOverflow = 406;
    if (exception.id == kNumberOverflow) {
      return Fail(&error_, Describe(PathOfNextValue()) + ": not a finite number (" + last_token +
                               " overflows a double)");
    }
    // `position` counts the bytes read, the offending one included.
    return Fail(&error_, "invalid JSON at " + LineColumn(text_, position > 0 ? position - 1 : 0) +
                             ": " + ParseErrorReason(exception.what()));
  }

 private:
  struct OpenContainer {
    Json* value;
    std::string key;  // objects: the key of the value being read
  };

  // Pointers stay valid: only the innermost open container grows, and object members are
  // map nodes.
  Json* Insert(Json value) {
    if (open_.empty()) {
      document_ = std::move(value);
      return &document_;
    }
    OpenContainer& top = open_.back();
    if (top.value->is_array()) {
      top.value->push_back(std::move(value));
      return &top.value->back();
    }
    Json& slot = (*top.value)[top.key];
    slot = std::move(value);
    return &slot;
  }

  bool Add(Json value) {
    Insert(std::move(value));
    return true;
  }

  bool Open(Json container) {
    Json* inserted = Insert(std::move(container));
    open_.push_back({inserted, ""});
    return true;
  }

  bool Close() {
    open_.pop_back();
    return true;
  }

  // Path of the innermost open container; the one below it is already inserted.
  std::string PathOfTop() const {
    std::string path;
    for (size_t i = 0; i + 1 < open_.size(); ++i) path = Child(path, open_[i], true);
    return path;
  }

  // Path of the value the parser is reading now, not yet inserted.
  std::string PathOfNextValue() const {
    if (open_.empty()) return "";
    return Child(PathOfTop(), open_.back(), false);
  }

  static std::string Child(const std::string& path, const OpenContainer& container,
                           bool child_inserted) {
    if (container.value->is_object()) return Join(path, container.key);
    const size_t size = container.value->size();
    return Index(path, child_inserted ? size - 1 : size);
  }

  const std::string& text_;
  Json document_;
  std::vector<OpenContainer> open_;
  std::string error_;
};

}  // namespace

bool ParseDocument(const std::string& text, Json* document, std::string* error) {
  DocumentBuilder builder(text);
  bool parsed = false;
  try {
    parsed = Json::sax_parse(text, &builder);
  } catch (const Json::exception& exception) {
    return Fail(error, std::string("invalid JSON: ") + exception.what());
  }
  if (!parsed) {
    return Fail(error, builder.error().empty() ? "invalid JSON" : builder.error());
  }
  *document = std::move(builder.document());
  return true;
}

// Checks that `value`, found at `path`, is an object holding only the given fields.
bool CheckObject(const Json& value, const std::string& path, Fields fields, std::string* error) {
  if (!value.is_object()) {
    return Fail(error, Describe(path) + ": expected an object, got " + value.type_name());
  }
  for (const auto& item : value.items()) {
    const bool known = std::any_of(fields.begin(), fields.end(),
                                   [&](const char* field) { return item.key() == field; });
    if (!known) {
      std::string expected;
      for (const char* field : fields) {
        if (!expected.empty()) expected += ", ";
        expected += field;
      }
      return Fail(error,
                  Join(path, item.key()) + ": unknown field (expected one of: " + expected + ")");
    }
  }
  return true;
}

// The field `key` of `object`; nullptr when it is absent, which is an error if `required`.
bool FindField(const Json& object, const std::string& path, const char* key, bool required,
               const Json** field, std::string* error) {
  const auto found = object.find(key);
  if (found == object.end()) {
    *field = nullptr;
    return required ? Fail(error, Join(path, key) + ": missing") : true;
  }
  *field = &*found;
  return true;
}

bool ToNumber(const Json& value, const std::string& path, double* number, std::string* error) {
  if (!value.is_number()) {
    return Fail(error, path + ": expected a number, got " + value.type_name());
  }
  const double parsed = value.get<double>();
  if (!std::isfinite(parsed)) return Fail(error, path + ": not a finite number");
  *number = parsed;
  return true;
}

// Integral numbers only; 100.0 counts as integral since JSON itself has just one number type.
bool ToInteger(const Json& value, const std::string& path, int* integer, std::string* error) {
  const std::string not_integer = path + ": expected an integer, got ";
  if (!value.is_number()) return Fail(error, not_integer + value.type_name());
  const std::string out_of_range = path + ": out of range (got " + value.dump() + ")";
  if (value.is_number_unsigned()) {
    const std::uint64_t parsed = value.get<std::uint64_t>();
    if (parsed > static_cast<std::uint64_t>(INT_MAX)) return Fail(error, out_of_range);
    *integer = static_cast<int>(parsed);
  } else if (value.is_number_integer()) {
    const std::int64_t parsed = value.get<std::int64_t>();
    if (parsed < INT_MIN || parsed > INT_MAX) return Fail(error, out_of_range);
    *integer = static_cast<int>(parsed);
  } else {
    const double parsed = value.get<double>();
    if (!std::isfinite(parsed) || parsed != std::floor(parsed)) {
      return Fail(error, not_integer + value.dump());
    }
    if (parsed < INT_MIN || parsed > INT_MAX) return Fail(error, out_of_range);
    *integer = static_cast<int>(parsed);
  }
  return true;
}

bool ReadNumber(const Json& object, const std::string& path, const char* key, double* number,
                std::string* error, bool required) {
  const Json* field = nullptr;
  if (!FindField(object, path, key, required, &field, error)) return false;
  return field == nullptr || ToNumber(*field, Join(path, key), number, error);
}

bool ReadInteger(const Json& object, const std::string& path, const char* key, int* integer,
                 std::string* error, bool required) {
  const Json* field = nullptr;
  if (!FindField(object, path, key, required, &field, error)) return false;
  return field == nullptr || ToInteger(*field, Join(path, key), integer, error);
}

bool ReadString(const Json& object, const std::string& path, const char* key, std::string* text,
                std::string* error, bool required) {
  const Json* field = nullptr;
  if (!FindField(object, path, key, required, &field, error)) return false;
  if (field == nullptr) return true;
  if (!field->is_string()) {
    return Fail(error, Join(path, key) + ": expected a string, got " + field->type_name());
  }
  *text = field->get<std::string>();
  return true;
}

// The sub-object `key` of `parent`, checked for unknown fields; nullptr if absent and optional.
bool ReadObject(const Json& parent, const char* key, Fields fields, bool required,
                const Json** object, std::string* error) {
  return FindField(parent, "", key, required, object, error) &&
         (*object == nullptr || CheckObject(**object, key, fields, error));
}

bool ReadTextFile(const std::string& path, const std::string& what, std::string* text,
                  std::string* error) {
  const auto cannot_read = [&](int error_number) {
    return Fail(error, "cannot read " + what + " \"" + path + "\": " + std::strerror(error_number));
  };
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return cannot_read(errno);
  text->clear();
  char buffer[1 << 16];
  size_t read = 0;
  while ((read = std::fread(buffer, 1, sizeof(buffer), file)) > 0) text->append(buffer, read);
  // A directory opens fine and only fails here, with EISDIR.
  const int read_error = std::ferror(file) ? errno : 0;
  std::fclose(file);
  if (read_error != 0) return cannot_read(read_error);
  return true;
}

}  // namespace stsopt::io

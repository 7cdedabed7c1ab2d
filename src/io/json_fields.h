// Strict reading of JSON documents, shared by the scenario and the solution readers: every
// error names the field by its path ("limits.rope_length[1]", "nlp_solution.x") and the reason.
#pragma once

#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace stsopt::io {

using Json = nlohmann::json;
using Fields = std::initializer_list<const char*>;

// Sets *error (when given) and returns false, so that a check reads `return Fail(...)`.
bool Fail(std::string* error, const std::string& message);

// Paths of fields: Join("limits", "sway_angle") is "limits.sway_angle", Index("x", 3) "x[3]".
std::string Join(const std::string& path, const std::string& key);
std::string Index(const std::string& path, size_t index);
std::string Describe(const std::string& path);  // "top level" for the empty path

// Parses `text` like nlohmann does, but reports the line and column of a syntax error, a
// number that overflows a double by its field, and refuses duplicate fields.
bool ParseDocument(const std::string& text, Json* document, std::string* error);

// Checks that `value`, found at `path`, is an object holding only the given fields.
bool CheckObject(const Json& value, const std::string& path, Fields fields, std::string* error);

// The field `key` of `object`; nullptr when it is absent, which is an error if `required`.
bool FindField(const Json& object, const std::string& path, const char* key, bool required,
               const Json** field, std::string* error);

bool ToNumber(const Json& value, const std::string& path, double* number, std::string* error);
// Integral numbers only; 100.0 counts as integral since JSON itself has just one number type.
bool ToInteger(const Json& value, const std::string& path, int* integer, std::string* error);

// A field of `object` (found at `path`); an absent optional field leaves the value as it is.
bool ReadNumber(const Json& object, const std::string& path, const char* key, double* number,
                std::string* error, bool required = true);
bool ReadInteger(const Json& object, const std::string& path, const char* key, int* integer,
                 std::string* error, bool required = false);
bool ReadString(const Json& object, const std::string& path, const char* key, std::string* text,
                std::string* error, bool required = true);

// The sub-object `key` of the top-level `parent`, checked for unknown fields; nullptr if absent
// and optional.
bool ReadObject(const Json& parent, const char* key, Fields fields, bool required,
                const Json** object, std::string* error);

// The whole file; `what` names it in the error ("cannot read <what> \"path\": reason").
bool ReadTextFile(const std::string& path, const std::string& what, std::string* text,
                  std::string* error);

}  // namespace stsopt::io

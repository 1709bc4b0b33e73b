#pragma once
// JSON for summary.json, metrics.json, diagnosis.json and the files analyses read back: nlohmann's
// json (Debian nlohmann-json3-dev) in its order-keeping form, so that a file lists its keys in the
// order they were written. What the library does not do for us is here: files read with errors that
// name the path, a fixed pretty format, and member lookup that neither inserts nor throws.
//
//   Json j = Json::object();
//   j["dt"] = 1e-6;
//   j["tool"]["name"] = "bucket";
//   j["gravity"] = Json::array({0.0, 0.0, -9.81});
//   writeFileAtomic(path, dumpJson(j) + "\n");
//
// Numbers: integers stay integers (seeds and step counts exact), doubles are written as the shortest
// text that reads back to the same bits. NaN and ±inf have no JSON form and are written as null.
#include <stdexcept>
#include <string>

// Reading a missing key from a const object (j["x"] on a const Json) is an assertion in nlohmann's
// json, undefined behaviour in a release build. Here a failed assertion stops the program with a
// message, in every build (it can fire inside noexcept functions, so it cannot throw). Code that
// reads files it did not write itself uses at(), findMember() or contains().
#ifndef JSON_ASSERT
namespace rasp {
[[noreturn]] void jsonAssertFailed(const char* condition, const char* file, int line);
}
#define JSON_ASSERT(cond) ((cond) ? static_cast<void>(0) : ::rasp::jsonAssertFailed(#cond, __FILE__, __LINE__))
#endif
#include <nlohmann/json.hpp>

namespace rasp {

using Json = nlohmann::ordered_json;

/// Pretty JSON, two spaces per level, no trailing newline (the form of every file we write).
std::string dumpJson(const Json& j);

/// Parses `text`; a syntax error throws std::runtime_error naming `what` (a path or "--flag"), the
/// line and the column.
Json parseJson(const std::string& text, const std::string& what);

/// Reads and parses a file; errors name the path (and line and column for a syntax error).
Json readJsonFile(const std::string& path);

/// The member `key` of an object, or nullptr if `j` is not an object or has no such member.
const Json* findMember(const Json& j, const std::string& key);

}  // namespace rasp

#include "sandbox/core/json.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rasp {

void jsonAssertFailed(const char* condition, const char* file, int line) {
    std::fprintf(stderr, "internal error: JSON assertion '%s' failed at %s:%d (a key missing from an object read as const?)\n",
                 condition, file, line);
    std::abort();
}

std::string dumpJson(const Json& j) {
    // Invalid UTF-8 in a string (a file name from the user) is replaced, not thrown: an output file
    // must always be written.
    return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

Json parseJson(const std::string& text, const std::string& what) {
    try {
        return Json::parse(text);
    } catch (const nlohmann::ordered_json::parse_error& e) {
        // e.byte is 1-based and points one past the offending character.
        const size_t at = e.byte > 0 ? std::min(e.byte - 1, text.size()) : 0;
        size_t line = 1, col = 1;
        for (size_t i = 0; i < at; ++i) {
            if (text[i] == '\n') {
                ++line;
                col = 1;
            } else {
                ++col;
            }
        }
        throw std::runtime_error(what + ": invalid JSON at line " + std::to_string(line) + ", column " +
                                 std::to_string(col) + ": " + e.what());
    }
}

Json readJsonFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    return parseJson(ss.str(), path);
}

const Json* findMember(const Json& j, const std::string& key) {
    if (!j.is_object()) return nullptr;
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
}

}  // namespace rasp

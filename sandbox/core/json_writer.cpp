#include "sandbox/core/json_writer.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace rasp {

namespace {

const char* typeName(Json::Type t) {
    switch (t) {
        case Json::Type::Null: return "null";
        case Json::Type::Bool: return "bool";
        case Json::Type::Int: return "integer";
        case Json::Type::Double: return "number";
        case Json::Type::String: return "string";
        case Json::Type::Array: return "array";
        case Json::Type::Object: return "object";
    }
    return "?";
}

[[noreturn]] void typeError(const char* expected, Json::Type found) {
    throw std::runtime_error(std::string("Json: expected ") + expected + ", found " + typeName(found));
}

// Exact integer value of a double, if it has one that fits an int64.
bool doubleToInt(double d, int64_t& out) {
    if (!(d >= -9223372036854775808.0 && d < 9223372036854775808.0) || d != std::floor(d)) return false;
    out = static_cast<int64_t>(d);
    return true;
}

void appendDouble(std::string& out, double d) {
    if (!std::isfinite(d)) {
        out += "null";
        return;
    }
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, d);  // shortest round-trip form
    size_t start = out.size();
    out.append(buf, r.ptr);
    // "3" would read back as an integer; keep doubles doubles.
    if (out.find_first_of(".e", start) == std::string::npos) out += ".0";
}

void appendString(std::string& out, const std::string& s) {
    static const char* hex = "0123456789abcdef";
    out += '"';
    for (char c : s) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    out += "\\u00";
                    out += hex[(c >> 4) & 0xf];
                    out += hex[c & 0xf];
                } else {
                    out += c;  // UTF-8 passes through unchanged
                }
        }
    }
    out += '"';
}

bool isScalar(const Json& j) { return !j.isArray() && !j.isObject(); }

void dumpTo(const Json& j, std::string& out, int indent, int depth) {
    auto newline = [&](int d) {
        out += '\n';
        out.append(size_t(indent) * size_t(d), ' ');
    };
    switch (j.type()) {
        case Json::Type::Null: out += "null"; return;
        case Json::Type::Bool: out += j.asBool() ? "true" : "false"; return;
        case Json::Type::Int: out += std::to_string(j.asInt()); return;
        case Json::Type::Double: appendDouble(out, j.asDouble()); return;
        case Json::Type::String: appendString(out, j.asString()); return;
        case Json::Type::Array: {
            const auto& a = j.asArray();
            bool oneLine = indent <= 0 || std::all_of(a.begin(), a.end(), isScalar);
            out += '[';
            for (size_t i = 0; i < a.size(); ++i) {
                if (i) out += indent > 0 && oneLine ? ", " : ",";
                if (!oneLine) newline(depth + 1);
                dumpTo(a[i], out, indent, depth + 1);
            }
            if (!oneLine && !a.empty()) newline(depth);
            out += ']';
            return;
        }
        case Json::Type::Object: {
            const auto& o = j.asObject();
            out += '{';
            bool first = true;
            for (const auto& [key, value] : o) {
                if (!first) out += ',';
                first = false;
                if (indent > 0) newline(depth + 1);
                appendString(out, key);
                out += indent > 0 ? ": " : ":";
                dumpTo(value, out, indent, depth + 1);
            }
            if (indent > 0 && !o.empty()) newline(depth);
            out += '}';
            return;
        }
    }
}

class Parser {
public:
    explicit Parser(const std::string& s) : s_(s) {}

    Json parseDocument() {
        Json v = value();
        ws();
        if (i_ != s_.size()) fail("unexpected text after the JSON value");
        return v;
    }

private:
    const std::string& s_;
    size_t i_ = 0;
    int depth_ = 0;
    static constexpr int kMaxDepth = 512;  // deep enough for any real file; keeps the stack bounded

    [[noreturn]] void fail(const std::string& what) const { failAt(what, i_); }
    [[noreturn]] void failAt(const std::string& what, size_t at) const {
        size_t line = 1, col = 1;
        for (size_t k = 0; k < at && k < s_.size(); ++k) {
            if (s_[k] == '\n') { ++line; col = 1; } else { ++col; }
        }
        throw JsonParseError("JSON parse error at offset " + std::to_string(at) + " (line " +
                                 std::to_string(line) + ", column " + std::to_string(col) + "): " + what,
                             at);
    }

    void ws() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r')) ++i_;
    }

    void expect(char c, const char* what) {
        ws();
        if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected ") + what);
        ++i_;
    }

    Json value() {
        ws();
        if (i_ >= s_.size()) fail("unexpected end of input, expected a value");
        switch (s_[i_]) {
            case '{': return object();
            case '[': return array();
            case '"': return Json(string());
            case 't': literal("true"); return Json(true);
            case 'f': literal("false"); return Json(false);
            case 'n': literal("null"); return Json();
            default:
                if (s_[i_] == '-' || (s_[i_] >= '0' && s_[i_] <= '9')) return number();
                fail(std::string("unexpected character '") + s_[i_] + "', expected a value");
        }
    }

    void literal(const char* word) {
        size_t n = std::strlen(word);
        if (s_.compare(i_, n, word) != 0) fail(std::string("invalid literal, expected '") + word + "'");
        i_ += n;
    }

    void enter() {
        if (++depth_ > kMaxDepth) fail("nesting deeper than " + std::to_string(kMaxDepth));
    }

    Json object() {
        enter();
        ++i_;  // '{'
        Json obj = Json::object();
        ws();
        if (i_ < s_.size() && s_[i_] == '}') {
            ++i_;
        } else {
            for (;;) {
                ws();
                if (i_ >= s_.size() || s_[i_] != '"') fail("expected a string key");
                std::string key = string();
                expect(':', "':' after object key");
                obj[key] = value();
                ws();
                if (i_ < s_.size() && s_[i_] == ',') { ++i_; continue; }
                expect('}', "',' or '}' in object");
                break;
            }
        }
        --depth_;
        return obj;
    }

    Json array() {
        enter();
        ++i_;  // '['
        Json arr = Json::array();
        ws();
        if (i_ < s_.size() && s_[i_] == ']') {
            ++i_;
        } else {
            for (;;) {
                arr.push_back(value());
                ws();
                if (i_ < s_.size() && s_[i_] == ',') { ++i_; continue; }
                expect(']', "',' or ']' in array");
                break;
            }
        }
        --depth_;
        return arr;
    }

    unsigned hex4() {
        if (i_ + 4 > s_.size()) fail("truncated \\u escape");
        unsigned v = 0;
        for (int k = 0; k < 4; ++k) {
            char c = s_[i_++];
            v <<= 4;
            if (c >= '0' && c <= '9') v |= unsigned(c - '0');
            else if (c >= 'a' && c <= 'f') v |= unsigned(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F') v |= unsigned(c - 'A' + 10);
            else failAt("invalid hex digit in \\u escape", i_ - 1);
        }
        return v;
    }

    static void appendUtf8(std::string& out, unsigned cp) {
        if (cp < 0x80) {
            out += char(cp);
        } else if (cp < 0x800) {
            out += char(0xC0 | (cp >> 6));
            out += char(0x80 | (cp & 0x3F));
        } else if (cp < 0x10000) {
            out += char(0xE0 | (cp >> 12));
            out += char(0x80 | ((cp >> 6) & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        } else {
            out += char(0xF0 | (cp >> 18));
            out += char(0x80 | ((cp >> 12) & 0x3F));
            out += char(0x80 | ((cp >> 6) & 0x3F));
            out += char(0x80 | (cp & 0x3F));
        }
    }

    std::string string() {
        size_t start = i_++;  // '"'
        std::string out;
        for (;;) {
            if (i_ >= s_.size()) failAt("unterminated string", start);
            char c = s_[i_];
            if (c == '"') { ++i_; return out; }
            if (static_cast<unsigned char>(c) < 0x20) fail("unescaped control character in string");
            if (c != '\\') { out += c; ++i_; continue; }
            size_t escAt = i_++;
            if (i_ >= s_.size()) failAt("unterminated string", start);
            switch (s_[i_++]) {
                case '"': out += '"'; break;
                case '\\': out += '\\'; break;
                case '/': out += '/'; break;
                case 'b': out += '\b'; break;
                case 'f': out += '\f'; break;
                case 'n': out += '\n'; break;
                case 'r': out += '\r'; break;
                case 't': out += '\t'; break;
                case 'u': {
                    unsigned cp = hex4();
                    if (cp >= 0xDC00 && cp <= 0xDFFF) failAt("unpaired low surrogate in \\u escape", escAt);
                    if (cp >= 0xD800 && cp <= 0xDBFF) {
                        if (s_.compare(i_, 2, "\\u") != 0) failAt("unpaired high surrogate in \\u escape", escAt);
                        i_ += 2;
                        unsigned lo = hex4();
                        if (lo < 0xDC00 || lo > 0xDFFF) failAt("invalid low surrogate in \\u escape", escAt);
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
                    }
                    appendUtf8(out, cp);
                    break;
                }
                default: failAt("invalid escape sequence", escAt);
            }
        }
    }

    Json number() {
        size_t start = i_;
        auto digits = [&] {
            size_t d = i_;
            while (i_ < s_.size() && s_[i_] >= '0' && s_[i_] <= '9') ++i_;
            return i_ > d;
        };
        if (s_[i_] == '-') ++i_;
        if (i_ < s_.size() && s_[i_] == '0') {
            ++i_;
        } else if (!digits()) {
            fail("invalid number");
        }
        bool integral = true;
        if (i_ < s_.size() && s_[i_] == '.') {
            ++i_;
            integral = false;
            if (!digits()) fail("expected digits after '.'");
        }
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            ++i_;
            integral = false;
            if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
            if (!digits()) fail("expected digits in exponent");
        }
        const char* b = s_.data() + start;
        const char* e = s_.data() + i_;
        if (integral) {
            int64_t v = 0;
            auto r = std::from_chars(b, e, v);
            if (r.ec == std::errc() && r.ptr == e) return Json(v);
            // too large for int64: fall through to double
        }
        double d = 0;
        auto r = std::from_chars(b, e, d);
        if (r.ec != std::errc() || r.ptr != e) failAt("number out of range", start);
        return Json(d);
    }
};

}  // namespace

bool Json::asBool() const {
    if (auto p = std::get_if<bool>(&v_)) return *p;
    typeError("bool", type());
}

double Json::asDouble() const {
    if (auto p = std::get_if<double>(&v_)) return *p;
    if (auto p = std::get_if<int64_t>(&v_)) return static_cast<double>(*p);
    typeError("number", type());
}

int64_t Json::asInt() const {
    if (auto p = std::get_if<int64_t>(&v_)) return *p;
    int64_t i = 0;
    if (auto p = std::get_if<double>(&v_)) {
        if (doubleToInt(*p, i)) return i;
        throw std::runtime_error("Json: expected integer, found non-integral number");
    }
    typeError("integer", type());
}

const std::string& Json::asString() const {
    if (auto p = std::get_if<std::string>(&v_)) return *p;
    typeError("string", type());
}

const Json::Array& Json::asArray() const {
    if (auto p = std::get_if<Array>(&v_)) return *p;
    typeError("array", type());
}

Json::Array& Json::asArray() {
    if (auto p = std::get_if<Array>(&v_)) return *p;
    typeError("array", type());
}

const Json::Object& Json::asObject() const {
    if (auto p = std::get_if<Object>(&v_)) return *p;
    typeError("object", type());
}

Json::Object& Json::asObject() {
    if (auto p = std::get_if<Object>(&v_)) return *p;
    typeError("object", type());
}

Json& Json::operator[](const std::string& key) {
    if (isNull()) v_ = Object{};
    Object& o = asObject();
    for (auto& kv : o)
        if (kv.first == key) return kv.second;
    o.emplace_back(key, Json());
    return o.back().second;
}

const Json* Json::find(const std::string& key) const {
    if (!isObject()) return nullptr;
    for (const auto& kv : asObject())
        if (kv.first == key) return &kv.second;
    return nullptr;
}

const Json& Json::at(const std::string& key) const {
    if (!isObject()) typeError("object", type());
    if (const Json* p = find(key)) return *p;
    throw std::runtime_error("Json: key '" + key + "' not found");
}

Json& Json::at(size_t i) {
    Array& a = asArray();
    if (i >= a.size())
        throw std::out_of_range("Json: index " + std::to_string(i) + " out of range (size " +
                                std::to_string(a.size()) + ")");
    return a[i];
}

const Json& Json::at(size_t i) const { return const_cast<Json*>(this)->at(i); }

void Json::push_back(Json v) {
    if (isNull()) v_ = Array{};
    asArray().push_back(std::move(v));
}

size_t Json::size() const {
    if (auto p = std::get_if<Array>(&v_)) return p->size();
    if (auto p = std::get_if<Object>(&v_)) return p->size();
    return 0;
}

std::string Json::dump(int indent) const {
    std::string out;
    dumpTo(*this, out, indent, 0);
    return out;
}

Json Json::parse(const std::string& text) { return Parser(text).parseDocument(); }

Json Json::parseFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
    std::ostringstream ss;
    ss << in.rdbuf();
    try {
        return parse(ss.str());
    } catch (const JsonParseError& e) {
        throw JsonParseError(path + ": " + e.what(), e.offset);
    }
}

bool operator==(const Json& a, const Json& b) {
    using T = Json::Type;
    if (a.isNumber() && b.isNumber()) {
        if (a.type() == T::Double && b.type() == T::Double) return a.asDouble() == b.asDouble();
        if (a.type() == T::Int && b.type() == T::Int) return a.asInt() == b.asInt();
        // Mixed: equal only if the double is exactly that integer (no rounding through double).
        const Json& d = a.type() == T::Double ? a : b;
        const Json& i = a.type() == T::Int ? a : b;
        int64_t di = 0;
        return doubleToInt(d.asDouble(), di) && di == i.asInt();
    }
    if (a.type() != b.type()) return false;
    switch (a.type()) {
        case T::Null: return true;
        case T::Bool: return a.asBool() == b.asBool();
        case T::String: return a.asString() == b.asString();
        case T::Array: return a.asArray() == b.asArray();
        case T::Object: {
            if (a.size() != b.size()) return false;
            for (const auto& kv : a.asObject()) {
                const Json* other = b.find(kv.first);
                if (!other || !(*other == kv.second)) return false;
            }
            return true;
        }
        default: return false;  // numbers handled above
    }
}

}  // namespace rasp

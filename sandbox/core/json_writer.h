#pragma once
// A small JSON value type for summary.json and metrics, and a strict parser so tests and analysis tools
// can read them back.
//
//   Json j = Json::object();
//   j["dt"] = 1e-6;
//   j["tool"]["name"] = "bucket";          // a null member becomes an object on first use
//   j["list"].push_back(3);                 // ... or an array
//   j["gravity"] = Json::array({0.0, 0.0, -9.81});
//   writeFileAtomic(path, j.dump() + "\n");
//
// Numbers: integers are kept as int64 (seeds and step counts stay exact), everything else as double.
// Doubles are printed as the shortest text that reads back to the same bits (std::to_chars, which,
// unlike printf, ignores the locale), and always with a '.' or exponent so they read back as doubles.
// NaN and ±inf have no JSON form and are written as null.
// Objects keep insertion order, so files read in the order they were written; lookup is linear, which
// is fine for the handful of keys a summary has. Members live in a std::list so that references stay
// valid when other keys are inserted (j["a"] = j["b"] evaluates j["b"] first, then inserts "a").
#include <cstdint>
#include <initializer_list>
#include <list>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace rasp {

/// Malformed JSON text. `offset` is the byte offset of the problem; what() also gives line and column.
struct JsonParseError : std::runtime_error {
    JsonParseError(const std::string& msg, size_t off) : std::runtime_error(msg), offset(off) {}
    size_t offset;
};

class Json {
public:
    using Array = std::vector<Json>;
    using Object = std::list<std::pair<std::string, Json>>;
    enum class Type { Null, Bool, Int, Double, String, Array, Object };

    Json() = default;
    Json(std::nullptr_t) {}
    Json(bool b) : v_(b) {}
    template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
    Json(T i) {
        // Unsigned values above INT64_MAX (only huge seeds) cannot be an int64; keep them as double.
        if constexpr (std::is_unsigned_v<T> && sizeof(T) >= sizeof(int64_t)) {
            if (i > static_cast<T>(INT64_MAX)) { v_ = static_cast<double>(i); return; }
        }
        v_ = static_cast<int64_t>(i);
    }
    template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
    Json(T d) : v_(static_cast<double>(d)) {}
    Json(const char* s) : v_(std::string(s)) {}
    Json(std::string s) : v_(std::move(s)) {}
    Json(Array a) : v_(std::move(a)) {}
    Json(Object o) : v_(std::move(o)) {}
    Json(const void*) = delete;  // a stray pointer would otherwise silently become a bool

    Json(const Json&) = default;
    Json(Json&&) = default;
    // Assignment goes through a temporary so that assigning a value's own member (node = node["x"])
    // does not destroy the source before it is copied.
    Json& operator=(const Json& o) {
        if (this != &o) v_ = Json(o).v_;
        return *this;
    }
    Json& operator=(Json&& o) {
        if (this != &o) {
            auto tmp = std::move(o.v_);
            v_ = std::move(tmp);
        }
        return *this;
    }

    static Json object() { return Json(Object{}); }
    static Json array(std::initializer_list<Json> items = {}) { return Json(Array(items)); }

    Type type() const { return static_cast<Type>(v_.index()); }
    bool isNull() const { return type() == Type::Null; }
    bool isBool() const { return type() == Type::Bool; }
    bool isNumber() const { return type() == Type::Int || type() == Type::Double; }
    bool isString() const { return type() == Type::String; }
    bool isArray() const { return type() == Type::Array; }
    bool isObject() const { return type() == Type::Object; }

    // Accessors throw std::runtime_error naming the expected and the actual type.
    bool asBool() const;
    double asDouble() const;  ///< Int or Double
    int64_t asInt() const;    ///< Int, or a Double with an exact integer value
    const std::string& asString() const;
    const Array& asArray() const;
    Array& asArray();
    const Object& asObject() const;
    Object& asObject();

    /// Object member, inserted as null if missing. A null Json becomes an empty object first.
    Json& operator[](const std::string& key);
    Json& operator[](const char* key) { return (*this)[std::string(key)]; }
    /// Read-only member access: like at(key).
    const Json& operator[](const std::string& key) const { return at(key); }
    const Json& operator[](const char* key) const { return at(std::string(key)); }
    /// Array element; throws std::out_of_range. (Template so that j[0] is not ambiguous with a key.)
    template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
    Json& operator[](I i) { return at(static_cast<size_t>(i)); }
    template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
    const Json& operator[](I i) const { return at(static_cast<size_t>(i)); }
    /// Member lookup that never inserts; throws std::runtime_error naming the key if it is missing.
    const Json& at(const std::string& key) const;
    Json& at(size_t i);
    const Json& at(size_t i) const;
    const Json* find(const std::string& key) const;  ///< nullptr if missing or not an object
    bool contains(const std::string& key) const { return find(key) != nullptr; }
    /// Appends to an array. A null Json becomes an empty array first.
    void push_back(Json v);
    size_t size() const;  ///< elements of an array or members of an object, else 0

    /// Pretty JSON with `indent` spaces per level; indent <= 0 gives one compact line. Arrays that hold
    /// only scalars stay on one line ("[1.0, 2.0, 3.0]"). No trailing newline.
    std::string dump(int indent = 2) const;
    /// Full JSON grammar (RFC 8259), one value with optional surrounding whitespace. \u escapes,
    /// including surrogate pairs, become UTF-8; other bytes pass through. Duplicate keys: last wins.
    static Json parse(const std::string& text);
    /// parse() of a file's content; errors name the path.
    static Json parseFile(const std::string& path);

    /// Deep equality. Numbers compare by value (Int 3 == Double 3.0); object member order is ignored.
    friend bool operator==(const Json& a, const Json& b);
    friend bool operator!=(const Json& a, const Json& b) { return !(a == b); }

private:
    std::variant<std::nullptr_t, bool, int64_t, double, std::string, Array, Object> v_;
};

}  // namespace rasp

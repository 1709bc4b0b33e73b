#include "sandbox/core/yaml_reader.h"

#include "sandbox/core/atomic_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/core/errors.h"

namespace rasp {

namespace {

std::string formatNumber(double v) {
    std::ostringstream s;
    s.precision(15);
    s << v;
    return s.str();
}

std::string joinPath(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
}

bool isUnder(const std::string& path, const std::string& prefix) {
    return path == prefix || (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
                              path[prefix.size()] == '.');
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

size_t levenshtein(const std::string& a, const std::string& b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// YAML 1.2 core-schema numbers. We parse them ourselves rather than through yaml-cpp's stream-based
// conversion so that exactly the YAML spellings are numbers (no hex floats, no "nan" words, no locale).
bool isDigits(const std::string& s, size_t begin, size_t end) {
    if (begin >= end) return false;
    for (size_t i = begin; i < end; ++i)
        if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
    return true;
}

bool looksLikeYamlInteger(const std::string& s) {
    const size_t start = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    return isDigits(s, start, s.size());
}

bool looksLikeYamlFloat(const std::string& s) {
    size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    const size_t mantissaStart = i;
    bool digits = false;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, digits = true;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, digits = true;
    }
    if (!digits || i == mantissaStart) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        if (!isDigits(s, i, s.size())) return false;
        i = s.size();
    }
    return i == s.size();
}

bool isYamlNonFinite(const std::string& s) {
    static const char* const spellings[] = {".nan", ".NaN", ".NAN", ".inf", ".Inf", ".INF", "+.inf", "+.Inf",
                                            "+.INF", "-.inf", "-.Inf", "-.INF"};
    return std::find(std::begin(spellings), std::end(spellings), s) != std::end(spellings);
}

// "both 'a' and 'b'" or "all of 'a', 'b', 'c'".
std::string bothOrAll(const std::vector<std::string>& present) {
    if (present.size() == 2) return "both '" + present[0] + "' and '" + present[1] + "'";
    return "all of " + quotedList(present);
}

// A quoted scalar ('1.0' or "1.0") carries the non-specific tag "!": the author wrote a string.
bool isQuoted(const YAML::Node& n) { return n.Tag() == "!"; }

}  // namespace

// ---------------------------------------------------------------------------------------------------------
bool Range::contains(double v) const {
    const bool aboveLo = loInclusive ? v >= lo : v > lo;
    const bool belowHi = hiInclusive ? v <= hi : v < hi;
    return aboveLo && belowHi;
}

std::string Range::describe() const {
    const bool finiteLo = std::isfinite(lo), finiteHi = std::isfinite(hi);
    if (finiteLo && finiteHi)
        return std::string(loInclusive ? "[" : "(") + formatNumber(lo) + ", " + formatNumber(hi) +
               (hiInclusive ? "]" : ")");
    if (finiteLo) return std::string(loInclusive ? ">= " : "> ") + formatNumber(lo);
    if (finiteHi) return std::string(hiInclusive ? "<= " : "< ") + formatNumber(hi);
    return "any value";
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string w = lower(word);
    std::string best;
    size_t bestDistance = std::numeric_limits<size_t>::max();
    for (const std::string& candidate : candidates) {
        const std::string c = lower(candidate);
        const size_t distance = levenshtein(w, c);
        const bool prefix = !w.empty() && (c.rfind(w, 0) == 0 || w.rfind(c, 0) == 0);
        if ((distance <= 2 || prefix) && distance < bestDistance) {
            best = candidate;
            bestDistance = distance;
        }
    }
    return best;
}

std::string quotedList(const std::vector<std::string>& names) {
    std::string out;
    for (size_t i = 0; i < names.size(); ++i) out += (i ? ", '" : "'") + names[i] + "'";
    return out;
}

std::string YamlSource::locate(const std::string& path, const YAML::Mark& mark) const {
    // The latest override covering the path wins (earlier ones below it were erased when it was applied).
    for (auto it = overridden.rbegin(); it != overridden.rend(); ++it)
        if (isUnder(path, it->first)) return it->second;
    if (mark.is_null()) return file;
    return file + ":" + std::to_string(mark.line + 1);
}

// ---------------------------------------------------------------------------------------------------------
YamlNode::YamlNode(YAML::Node node, std::shared_ptr<const YamlSource> source, std::string path, YAML::Mark mark)
    : node_(node), source_(std::move(source)), path_(std::move(path)), mark_(mark) {}

YamlNode& YamlNode::operator=(const YamlNode& other) {
    node_.reset(other.node_);  // not node_ = ...: that would overwrite the tree node we refer to
    source_ = other.source_;
    path_ = other.path_;
    mark_ = other.mark_;
    return *this;
}

std::string YamlNode::location() const { return source_->locate(path_, mark_); }

std::string YamlNode::where() const { return location() + " (" + (path_.empty() ? "top level" : path_) + ")"; }

std::string YamlNode::describe() const {
    if (!node_.IsDefined() || node_.IsNull()) return path_.empty() ? "an empty document" : "an empty value";
    if (node_.IsScalar()) {
        const std::string& s = node_.Scalar();
        if (isQuoted(node_)) return "the string \"" + s + "\"";
        if (looksLikeYamlFloat(s) || isYamlNonFinite(s)) return s;
        return "'" + s + "'";
    }
    if (node_.IsMap()) return node_.size() == 0 ? "an empty map" : "a map";
    // Short sequences of scalars are shown as written, so "[0, 0, 0]" appears in the message.
    const bool allScalars =
        std::all_of(node_.begin(), node_.end(), [](const YAML::Node& n) { return n.IsScalar(); });
    if (allScalars && node_.size() <= 8) {
        std::string out = "[";
        for (size_t i = 0; i < node_.size(); ++i) out += (i ? ", " : "") + node_[i].Scalar();
        return out + "]";
    }
    return "a sequence of " + std::to_string(node_.size()) + (node_.size() == 1 ? " item" : " items");
}

void YamlNode::fail(const std::string& message) const { throw InputError(where() + ": " + message); }

void YamlNode::failExpected(const std::string& expected) const {
    fail("expected " + expected + ", found " + describe());
}

YamlNode YamlNode::child(const YAML::Node& node, const std::string& key, const YAML::Mark& keyMark) const {
    return YamlNode(node, source_, joinPath(path_, key), keyMark);
}

// --- maps ------------------------------------------------------------------------------------------------
void YamlNode::expectAnyMap() const {
    if (!node_.IsMap()) failExpected("a map");
    std::vector<std::pair<std::string, int>> seen;  // key, line
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        const YAML::Node key = it->first;  // a copy: `it->` yields a temporary proxy
        if (!key.IsScalar())
            throw InputError(source_->locate(path_, key.Mark()) + " (" + (path_.empty() ? "top level" : path_) +
                             "): map keys must be plain names, found a " +
                             (key.IsMap() ? "map" : key.IsSequence() ? "sequence" : "null key"));
        const std::string& name = key.Scalar();
        // yaml-cpp keeps both copies of a repeated key; which one wins would be an accident, so refuse.
        for (const auto& [other, line] : seen)
            if (other == name)
                YamlNode(it->second, source_, joinPath(path_, name), key.Mark())
                    .fail("duplicate key '" + name + "' (first given at line " + std::to_string(line + 1) + ")");
        seen.emplace_back(name, key.Mark().line);
    }
}

void YamlNode::expectMap(const std::vector<std::string>& allowed) const {
    expectAnyMap();
    for (auto it = node_.begin(); it != node_.end(); ++it) {
        const std::string key = it->first.Scalar();
        if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
        std::string message = "unknown key '" + key + "' at " +
                              source_->locate(joinPath(path_, key), it->first.Mark()) + " (" +
                              (path_.empty() ? "top level" : path_) + ")";
        const std::string suggestion = closestMatch(key, allowed);
        if (!suggestion.empty())
            message += "; did you mean '" + suggestion + "'?";
        else
            message += "; allowed keys: " + quotedList(allowed);
        throw InputError(message);
    }
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
    if (!node_.IsMap()) failExpected("a map");
    for (auto it = node_.begin(); it != node_.end(); ++it)
        if (it->first.IsScalar() && it->first.Scalar() == key) return child(it->second, key, it->first.Mark());
    return std::nullopt;
}

bool YamlNode::has(const std::string& key) const { return find(key).has_value(); }

YamlNode YamlNode::at(const std::string& key, const std::string& meaning) const {
    std::optional<YamlNode> n = find(key);
    if (!n) fail("missing required key '" + key + "'" + (meaning.empty() ? "" : " (" + meaning + ")"));
    return *n;
}

std::vector<std::pair<std::string, YamlNode>> YamlNode::entries() const {
    expectAnyMap();
    std::vector<std::pair<std::string, YamlNode>> out;
    for (auto it = node_.begin(); it != node_.end(); ++it)
        out.emplace_back(it->first.Scalar(), child(it->second, it->first.Scalar(), it->first.Mark()));
    return out;
}

std::string YamlNode::exactlyOneOf(const std::vector<std::string>& keys, const std::string& meaning) const {
    std::vector<std::string> present;
    for (const std::string& k : keys)
        if (has(k)) present.push_back(k);
    const std::string expected = "exactly one of " + quotedList(keys) + (meaning.empty() ? "" : " (" + meaning + ")");
    if (present.empty()) fail("expected " + expected + ", found none of them");
    if (present.size() > 1) fail("expected " + expected + ", found " + bothOrAll(present));
    return present.front();
}

std::string YamlNode::atMostOneOf(const std::vector<std::string>& keys) const {
    std::vector<std::string> present;
    for (const std::string& k : keys)
        if (has(k)) present.push_back(k);
    if (present.size() > 1) fail("expected at most one of " + quotedList(keys) + ", found " + bothOrAll(present));
    return present.empty() ? std::string() : present.front();
}

// --- sequences -------------------------------------------------------------------------------------------
void YamlNode::expectSequence() const {
    if (!node_.IsSequence()) failExpected("a sequence");
}

size_t YamlNode::size() const { return node_.IsDefined() ? node_.size() : 0; }

std::vector<YamlNode> YamlNode::items() const {
    expectSequence();
    std::vector<YamlNode> out;
    out.reserve(node_.size());
    for (size_t i = 0; i < node_.size(); ++i) {
        const YAML::Node item = node_[i];
        out.emplace_back(item, source_, joinPath(path_, std::to_string(i)), item.Mark());
    }
    return out;
}

// --- values ----------------------------------------------------------------------------------------------
void YamlNode::requireScalar(const std::string& expected) const {
    if (!node_.IsScalar()) failExpected(expected);
}

double YamlNode::asDouble(const Range& range) const {
    requireScalar("a number");
    const std::string& s = node_.Scalar();
    if (isQuoted(node_)) failExpected("a number (remove the quotes)");
    if (isYamlNonFinite(s)) failExpected("a finite number");
    if (!looksLikeYamlFloat(s)) failExpected("a number");
    const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
    double v = 0;
    const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), v);
    if (ec == std::errc::result_out_of_range || !std::isfinite(v)) failExpected("a finite number");
    if (ec != std::errc() || end != s.data() + s.size()) failExpected("a number");
    if (!range.contains(v)) {
        const bool bounded = std::isfinite(range.lo) && std::isfinite(range.hi);
        fail("expected a value " + std::string(bounded ? "in " : "") + range.describe() + ", found " + s);
    }
    return v;
}

int YamlNode::asInt(const Range& range) const {
    requireScalar("an integer");
    const std::string& s = node_.Scalar();
    if (isQuoted(node_)) failExpected("an integer (remove the quotes)");
    if (!looksLikeYamlInteger(s)) failExpected("an integer");
    const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
    int v = 0;
    const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) failExpected("an integer that fits in 32 bits");
    if (!range.contains(v)) {
        const bool bounded = std::isfinite(range.lo) && std::isfinite(range.hi);
        fail("expected an integer " + std::string(bounded ? "in " : "") + range.describe() + ", found " + s);
    }
    return v;
}

uint64_t YamlNode::asUint64() const {
    requireScalar("a non-negative integer");
    const std::string& s = node_.Scalar();
    if (isQuoted(node_) || !looksLikeYamlInteger(s) || s[0] == '-') failExpected("a non-negative integer");
    const char* begin = s.data() + (s[0] == '+' ? 1 : 0);
    uint64_t v = 0;
    const auto [end, ec] = std::from_chars(begin, s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size()) failExpected("a non-negative integer that fits in 64 bits");
    return v;
}

bool YamlNode::asBool() const {
    requireScalar("true or false");
    bool v = false;
    if (isQuoted(node_) || !YAML::convert<bool>::decode(node_, v)) failExpected("true or false");
    return v;
}

std::string YamlNode::asString() const {
    requireScalar("a string");
    return node_.Scalar();
}

Vec3 YamlNode::asVec3() const {
    if (!node_.IsSequence() || node_.size() != 3) failExpected("a sequence of 3 numbers [x, y, z]");
    const std::vector<YamlNode> xyz = items();
    return Vec3(xyz[0].asDouble(), xyz[1].asDouble(), xyz[2].asDouble());
}

Vec3 YamlNode::asDirection() const {
    const Vec3 v = asVec3();
    if (v.norm() == 0.0) failExpected("a non-zero direction vector");
    return v.normalized();
}

std::string YamlNode::asEnum(const std::vector<std::string>& allowed) const {
    requireScalar("one of " + quotedList(allowed));
    const std::string& s = node_.Scalar();
    if (std::find(allowed.begin(), allowed.end(), s) != allowed.end()) return s;
    const std::string suggestion = closestMatch(s, allowed);
    fail("expected one of " + quotedList(allowed) + ", found '" + s + "'" +
         (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?"));
}

// --- required / optional children ------------------------------------------------------------------------
double YamlNode::requireDouble(const std::string& key, const std::string& meaning, const Range& range) const {
    return at(key, meaning).asDouble(range);
}
int YamlNode::requireInt(const std::string& key, const std::string& meaning, const Range& range) const {
    return at(key, meaning).asInt(range);
}
uint64_t YamlNode::requireUint64(const std::string& key, const std::string& meaning) const {
    return at(key, meaning).asUint64();
}
bool YamlNode::requireBool(const std::string& key, const std::string& meaning) const {
    return at(key, meaning).asBool();
}
std::string YamlNode::requireString(const std::string& key, const std::string& meaning) const {
    return at(key, meaning).asString();
}
Vec3 YamlNode::requireVec3(const std::string& key, const std::string& meaning) const {
    return at(key, meaning).asVec3();
}
Vec3 YamlNode::requireDirection(const std::string& key, const std::string& meaning) const {
    return at(key, meaning).asDirection();
}
std::string YamlNode::requireEnum(const std::string& key, const std::string& meaning,
                                  const std::vector<std::string>& allowed) const {
    return at(key, meaning).asEnum(allowed);
}

std::optional<double> YamlNode::optionalDouble(const std::string& key, const Range& range) const {
    if (auto n = find(key)) return n->asDouble(range);
    return std::nullopt;
}
std::optional<int> YamlNode::optionalInt(const std::string& key, const Range& range) const {
    if (auto n = find(key)) return n->asInt(range);
    return std::nullopt;
}
std::optional<bool> YamlNode::optionalBool(const std::string& key) const {
    if (auto n = find(key)) return n->asBool();
    return std::nullopt;
}
std::optional<std::string> YamlNode::optionalString(const std::string& key) const {
    if (auto n = find(key)) return n->asString();
    return std::nullopt;
}
std::optional<Vec3> YamlNode::optionalVec3(const std::string& key) const {
    if (auto n = find(key)) return n->asVec3();
    return std::nullopt;
}
std::optional<Vec3> YamlNode::optionalDirection(const std::string& key) const {
    if (auto n = find(key)) return n->asDirection();
    return std::nullopt;
}
std::optional<std::string> YamlNode::optionalEnum(const std::string& key,
                                                  const std::vector<std::string>& allowed) const {
    if (auto n = find(key)) return n->asEnum(allowed);
    return std::nullopt;
}

// ---------------------------------------------------------------------------------------------------------
YamlDocument::YamlDocument(YAML::Node root, std::string fileName)
    : root_(root), source_(std::make_shared<YamlSource>()) {
    source_->file = std::move(fileName);
}

YamlDocument YamlDocument::fromString(const std::string& text, const std::string& fileName) {
    try {
        return YamlDocument(YAML::Load(text), fileName);
    } catch (const YAML::Exception& e) {
        std::string where = fileName;
        if (!e.mark.is_null()) where += ":" + std::to_string(e.mark.line + 1);
        std::string message = where + ": YAML syntax error: " + e.msg;
        if (!e.mark.is_null()) message += " (column " + std::to_string(e.mark.column + 1) + ")";
        throw InputError(message);
    }
}

YamlDocument YamlDocument::fromFile(const std::string& path) {
    return fromString(readWholeFile(path), path);
}

YamlNode YamlDocument::root() const { return YamlNode(root_, source_, "", root_.Mark()); }

void YamlDocument::applyOverrides(const std::vector<std::string>& assignments) {
    for (const std::string& a : assignments) applyOverride(a);
}

void YamlDocument::applyOverride(const std::string& assignment, const std::string& origin) {
    const std::string name = origin.empty() ? source_->file + ", --set '" + assignment + "'" : origin;
    auto fail = [&](const std::string& why) -> void { throw InputError(name + ": " + why); };

    const size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0) fail("expected KEY.PATH=VALUE, e.g. time.dt=1e-6");
    std::vector<std::string> parts;
    {
        std::string keyPath = assignment.substr(0, eq);
        size_t start = 0;
        while (true) {
            const size_t dot = keyPath.find('.', start);
            parts.push_back(keyPath.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
            if (parts.back().empty()) fail("empty component in key path '" + keyPath + "'");
            if (dot == std::string::npos) break;
            start = dot + 1;
        }
    }
    YAML::Node value;
    try {
        value = YAML::Load(assignment.substr(eq + 1));
    } catch (const YAML::Exception& e) {
        fail("the value is not valid YAML: " + e.msg);
    }

    auto record = [&](const std::string& path) {
        auto& o = source_->overridden;
        o.erase(std::remove_if(o.begin(), o.end(), [&](const auto& entry) { return isUnder(entry.first, path); }),
                o.end());
        o.emplace_back(path, name);
    };

    // Walk with reset(): assigning a YAML::Node variable would overwrite the node it refers to.
    YAML::Node cur;
    cur.reset(root_);
    std::string walked;
    for (size_t i = 0; i < parts.size(); ++i) {
        const std::string& part = parts[i];
        const bool last = i + 1 == parts.size();
        const std::string here = joinPath(walked, part);
        const std::string shownParent = walked.empty() ? "the top level" : "'" + walked + "'";
        YAML::Node next;
        if (cur.IsSequence()) {
            size_t index = 0;
            const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
            if (ec != std::errc() || end != part.data() + part.size())
                fail(shownParent + " is a sequence, so '" + part + "' must be an index 0.." +
                     std::to_string(cur.size()) + "-1");
            if (index >= cur.size())
                fail("index " + part + " is out of range: " + shownParent + " has " + std::to_string(cur.size()) +
                     (cur.size() == 1 ? " item" : " items"));
            next.reset(cur[index]);
        } else if (cur.IsMap() || cur.IsNull()) {
            next.reset(cur[part]);  // a pending entry, inserted into the map once assigned
        } else {
            fail(shownParent + " is a scalar (" + source_->locate(walked, cur.Mark()) + "), so it has no key '" +
                 part + "'");
        }
        if (last) {
            next = value;  // intended write: replaces the node's content in the tree
            record(here);
        } else if (!next.IsDefined()) {
            next = YAML::Node(YAML::NodeType::Map);
            record(here);
        }
        cur.reset(next);
        walked = here;
    }
}

}  // namespace rasp

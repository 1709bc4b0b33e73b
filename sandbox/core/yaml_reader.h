#pragma once
// Checked reading of YAML input files (scenes, and any later analysis/config file).
//
// A YamlNode is a YAML::Node that also knows the file it came from, the dotted key path that leads to it
// ("materials.zirconia.density", "tools.0.motion") and the line of the key that names it. With that,
// every error can say where and what:
//     scenes/x.yaml:12 (materials.zirconia.poisson_ratio): expected a value in (-1, 0.5), found 0.7
//     unknown key 'frction' at scenes/x.yaml:12 (materials.zirconia); did you mean 'friction'?
//     scenes/x.yaml:9 (time): missing required key 'dt' (time step [s])
// All errors are rasp::InputError (sandbox/core/errors.h).
//
// Design choices:
// - Maps are opened with the complete list of allowed keys (expectMap), and unknown keys are reported at
//   that moment, before any required key is looked up: a typo such as 'frction' then produces "did you
//   mean 'friction'?" instead of the less helpful "missing required key 'friction'". Tracking the keys
//   actually read and complaining at the end was rejected: a forgotten final check would silently accept
//   typos, and optional branches would need to be "touched" to count as known.
// - Numbers must be YAML numbers: a quoted "1.0" or a word is rejected, and .nan/.inf are rejected with
//   their own message, because a NaN material property poisons a whole run without any error.
// - --set overrides edit the YAML tree before validation, so an overridden value gets exactly the same
//   checks as one written in the file; messages for such values name the override instead of a line.
// - yaml-cpp's Node has reference semantics: assigning one Node variable to another overwrites the
//   referenced tree node. YamlNode's assignment therefore rebinds (Node::reset) instead.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sandbox/core/types.h"

namespace rasp {

/// A numeric interval for range checks. describe() gives the text used in messages: "(-1, 0.5)",
/// "(0, 1]", "> 0", ">= 0".
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool loInclusive = false;
    bool hiInclusive = false;

    static Range any() { return {}; }
    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
    static Range nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
    static Range atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
    static Range open(double lo, double hi) { return {lo, hi, false, false}; }            ///< (lo, hi)
    static Range closed(double lo, double hi) { return {lo, hi, true, true}; }            ///< [lo, hi]
    static Range openClosed(double lo, double hi) { return {lo, hi, false, true}; }       ///< (lo, hi]

    bool contains(double v) const;
    std::string describe() const;
};

/// The candidate closest to `word` if it is plausibly a typo of it: Levenshtein distance ≤ 2, or one is a
/// prefix of the other (case-insensitive). Empty if nothing is close. Ties go to the earlier candidate.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

/// "'a', 'b', 'c'" — for messages listing allowed names.
std::string quotedList(const std::vector<std::string>& names);

/// Shared by all nodes of one document: the file name and which key paths were written by --set.
struct YamlSource {
    std::string file;
    /// (key path, where the override came from) for every path set or created by an override, in
    /// application order; the second member is shown in messages ("FILE, --set 'a.b=v'").
    std::vector<std::pair<std::string, std::string>> overridden;
    /// "FILE:LINE", or the override's origin when `path` lies under an overridden path.
    std::string locate(const std::string& path, const YAML::Mark& mark) const;
};

class YamlNode {
public:
    YamlNode(YAML::Node node, std::shared_ptr<const YamlSource> source, std::string path, YAML::Mark mark);
    YamlNode(const YamlNode&) = default;
    YamlNode& operator=(const YamlNode& other);  // rebinds; never writes into the YAML tree

    // --- identity and messages ----------------------------------------------------------------------
    const std::string& path() const { return path_; }  ///< dotted key path, "" for the document root
    const std::string& file() const { return source_->file; }
    std::string location() const;  ///< "FILE:LINE" (1-based), or the --set override that wrote this node
    std::string where() const;     ///< "FILE:LINE (key.path)"; the root's path shows as "top level"
    /// What this node is, for "found ...": the scalar text as written, "a map", "a sequence of 2 items".
    std::string describe() const;
    /// Throws InputError "FILE:LINE (key.path): <message>".
    [[noreturn]] void fail(const std::string& message) const;
    /// Throws "FILE:LINE (key.path): expected <expected>, found <describe()>".
    [[noreturn]] void failExpected(const std::string& expected) const;
    const YAML::Node& raw() const { return node_; }

    bool isMap() const { return node_.IsMap(); }
    bool isSequence() const { return node_.IsSequence(); }
    bool isScalar() const { return node_.IsScalar(); }
    bool isNull() const { return node_.IsNull(); }

    // --- maps -----------------------------------------------------------------------------------------
    /// Requires a map whose keys are all in `allowed` and appear once. Unknown key → error with a
    /// did-you-mean suggestion, or the list of allowed keys when nothing is close.
    void expectMap(const std::vector<std::string>& allowed) const;
    /// Requires a map with any (unique, scalar) keys, e.g. `materials: {name: {...}}`.
    void expectAnyMap() const;
    bool has(const std::string& key) const;
    /// Required child; missing → "FILE:LINE (path): missing required key 'KEY' (meaning)".
    YamlNode at(const std::string& key, const std::string& meaning) const;
    std::optional<YamlNode> find(const std::string& key) const;
    /// Key/value pairs in file order (for maps keyed by user names).
    std::vector<std::pair<std::string, YamlNode>> entries() const;
    /// Exactly one of `keys` must be present; returns it. None → "expected one of ...", several → error.
    std::string exactlyOneOf(const std::vector<std::string>& keys, const std::string& meaning) const;
    /// At most one of `keys` may be present; returns it, or "" if none is.
    std::string atMostOneOf(const std::vector<std::string>& keys) const;

    // --- sequences ------------------------------------------------------------------------------------
    void expectSequence() const;
    size_t size() const;
    /// Items of a required sequence, with paths "path.0", "path.1", …
    std::vector<YamlNode> items() const;

    // --- this node as a value -------------------------------------------------------------------------
    double asDouble(const Range& range = Range::any()) const;  ///< finite YAML number within range
    int asInt(const Range& range = Range::any()) const;        ///< YAML integer (no fraction) within range
    uint64_t asUint64() const;                                  ///< non-negative YAML integer
    bool asBool() const;                                        ///< true/false (also yes/no/on/off)
    std::string asString() const;                               ///< any scalar, as written
    Vec3 asVec3() const;                                        ///< [x, y, z] of numbers
    /// A non-zero [x, y, z], returned normalized (axes, normals).
    Vec3 asDirection() const;
    /// One of `allowed` (with a did-you-mean suggestion otherwise).
    std::string asEnum(const std::vector<std::string>& allowed) const;

    // --- required / optional children (shorthands for at(key, meaning).asX() and find(key)) -----------
    double requireDouble(const std::string& key, const std::string& meaning,
                         const Range& range = Range::any()) const;
    int requireInt(const std::string& key, const std::string& meaning, const Range& range = Range::any()) const;
    uint64_t requireUint64(const std::string& key, const std::string& meaning) const;
    bool requireBool(const std::string& key, const std::string& meaning) const;
    std::string requireString(const std::string& key, const std::string& meaning) const;
    Vec3 requireVec3(const std::string& key, const std::string& meaning) const;
    Vec3 requireDirection(const std::string& key, const std::string& meaning) const;
    std::string requireEnum(const std::string& key, const std::string& meaning,
                            const std::vector<std::string>& allowed) const;

    std::optional<double> optionalDouble(const std::string& key, const Range& range = Range::any()) const;
    std::optional<int> optionalInt(const std::string& key, const Range& range = Range::any()) const;
    std::optional<bool> optionalBool(const std::string& key) const;
    std::optional<std::string> optionalString(const std::string& key) const;
    std::optional<Vec3> optionalVec3(const std::string& key) const;
    std::optional<Vec3> optionalDirection(const std::string& key) const;
    std::optional<std::string> optionalEnum(const std::string& key, const std::vector<std::string>& allowed) const;

private:
    YamlNode child(const YAML::Node& node, const std::string& key, const YAML::Mark& keyMark) const;
    void requireScalar(const std::string& expected) const;

    YAML::Node node_;
    std::shared_ptr<const YamlSource> source_;
    std::string path_;
    YAML::Mark mark_;  ///< line of the key naming this node (map values), else of the node itself
};

/// A parsed YAML file plus the --set overrides applied to it.
class YamlDocument {
public:
    /// Parses `text`; a syntax error becomes InputError "FILE:LINE: YAML syntax error: ...".
    static YamlDocument fromString(const std::string& text, const std::string& fileName);
    /// Reads and parses a file; an unreadable file is an InputError naming it and the reason.
    static YamlDocument fromFile(const std::string& path);

    /// Applies "a.b.c=value": the value is parsed as YAML; an integer component indexes a sequence
    /// ("tools.0.motion.rotation.rpm=1000"); missing intermediate map keys are created. A path that
    /// cannot be applied (indexing a scalar, index out of range, malformed text) is an InputError
    /// naming the override.
    /// `origin` names where the assignment came from in messages (default "FILE, --set '...'"; a variant
    /// scene's `set:` entry passes "VARIANT:LINE (set 'a.b')").
    void applyOverride(const std::string& assignment, const std::string& origin = "");
    void applyOverrides(const std::vector<std::string>& assignments);

    YamlNode root() const;
    const std::string& file() const { return source_->file; }

private:
    YamlDocument(YAML::Node root, std::string fileName);
    YAML::Node root_;
    std::shared_ptr<YamlSource> source_;
};

}  // namespace rasp

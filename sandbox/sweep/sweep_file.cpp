#include "sandbox/sweep/sweep_file.h"

#include <cmath>
#include <filesystem>

#include "sandbox/core/errors.h"
#include "sandbox/scene/scene.h"
#include "sandbox/core/yaml_reader.h"

namespace rasp {

namespace fs = std::filesystem;

const char* methodName(SweepMethod m) {
    switch (m) {
        case SweepMethod::Oat: return "oat";
        case SweepMethod::Morris: return "morris";
        case SweepMethod::Sobol: return "sobol";
    }
    return "?";
}

double SweepParameter::atUnit(double u) const {
    if (logScale) return std::exp(std::log(lo) + u * (std::log(hi) - std::log(lo)));
    return lo + u * (hi - lo);
}

namespace {

/// The node at dotted `key` of a YAML tree (integer parts index sequences), or an undefined node.
YAML::Node nodeAt(const YAML::Node& root, const std::string& key) {
    YAML::Node cur;
    cur.reset(root);
    size_t start = 0;
    while (true) {
        const size_t dot = key.find('.', start);
        const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
        YAML::Node next;
        if (cur.IsSequence()) {
            char* end = nullptr;
            const unsigned long i = std::strtoul(part.c_str(), &end, 10);
            if (part.empty() || *end != '\0' || i >= cur.size()) return YAML::Node(YAML::NodeType::Undefined);
            next.reset(cur[i]);
        } else if (cur.IsMap()) {
            const YAML::Node& c = cur;  // const lookup: never inserts
            if (!c[part]) return YAML::Node(YAML::NodeType::Undefined);
            next.reset(c[part]);
        } else {
            return YAML::Node(YAML::NodeType::Undefined);
        }
        cur.reset(next);
        if (dot == std::string::npos) return cur;
        start = dot + 1;
    }
}

std::string emitFlow(const YAML::Node& n) {
    YAML::Emitter e;
    e << YAML::Flow << n;
    return e.c_str();
}

/// The parameter `name` (its map pn) of a sweep whose definition so far is d; scene is the base scene with
/// the sweep's `set:` applied, where the parameter's key must hold a number.
SweepParameter parseParameter(const std::string& name, const YamlNode& pn, const SweepDef& d,
                              const std::string& method, const YamlDocument& scene) {
    pn.expectMap({"key", "range", "levels", "base", "scale"});
    SweepParameter p;
    p.name = name;
    p.key = pn.requireString("key", "scene key path, e.g. interactions.1.friction");
    const YAML::Node inScene = nodeAt(scene.root().raw(), p.key);
    if (!inScene || !inScene.IsScalar())
        pn.at("key", "").fail("the base scene '" + d.baseScene + "' has no number at '" + p.key +
                              "' (a parameter must replace an existing value)");
    const YamlNode sceneValue(inScene, std::make_shared<YamlSource>(YamlSource{d.baseScene, {}}), p.key,
                              inScene.Mark());
    const double sceneBase = sceneValue.asDouble();
    {
        const std::string t = inScene.Scalar();
        p.integer = t.find_first_of(".eE") == std::string::npos;
    }
    for (const auto& other : d.parameters)
        if (other.key == p.key) pn.at("key", "").fail("key '" + p.key + "' is already varied by '" + other.name + "'");
    if (auto s = pn.optionalEnum("scale", {"linear", "log"})) p.logScale = *s == "log";
    if (auto r = pn.find("range")) {
        r->expectSequence();
        if (r->size() != 2) r->failExpected("[low, high]");
        p.lo = r->items()[0].asDouble();
        p.hi = r->items()[1].asDouble();
        if (!(p.lo < p.hi)) r->failExpected("[low, high] with low < high");
        if (p.logScale && p.lo <= 0) r->failExpected("a positive range for scale: log");
        p.hasRange = true;
    }
    if (auto l = pn.find("levels")) {
        if (d.method != SweepMethod::Oat)
            l->fail("levels are for method 'oat'; " + method + " samples the parameter's range: give 'range'");
        l->expectSequence();
        if (l->size() < 1) l->failExpected("at least one level");
        for (const YamlNode& v : l->items()) p.levels.push_back(v.asDouble());
    } else if (p.hasRange && d.method == SweepMethod::Oat) {
        p.levels = {p.lo, p.hi};
    }
    if (d.method == SweepMethod::Oat && p.levels.empty())
        pn.fail("missing 'levels' or 'range' (the values one-at-a-time moves the parameter to)");
    if (d.method != SweepMethod::Oat && !p.hasRange) pn.fail("missing 'range' ([low, high], " + method + " samples it)");
    p.base = pn.has("base") ? pn.at("base", "").asDouble() : sceneBase;
    if (d.method != SweepMethod::Oat && pn.has("base"))
        pn.at("base", "").fail("'base' is for method 'oat' only");
    return p;
}

}  // namespace

SweepDef loadSweep(const std::string& path, const std::vector<std::string>& extraSets) {
    const YamlDocument doc = YamlDocument::fromFile(path);
    const YamlNode root = doc.root();
    root.expectMap({"base_scene", "set", "method", "parameters", "metrics", "repeats", "morris", "sobol",
                    "case_threads"});
    SweepDef d;
    d.file = path;
    const YamlNode sceneNode = root.at("base_scene", "the scene every case runs, relative to this file");
    d.baseScene = (fs::path(path).parent_path() / sceneNode.asString()).lexically_normal().string();
    if (!fs::exists(d.baseScene)) sceneNode.fail("cannot read base scene '" + d.baseScene + "'");
    if (auto set = root.find("set")) {
        set->expectAnyMap();
        for (const auto& [key, value] : set->entries()) d.sets.push_back(key + "=" + emitFlow(value.raw()));
    }
    for (const std::string& s : extraSets) d.sets.push_back(s);

    const std::string method = root.requireEnum("method", "sensitivity method", {"oat", "morris", "sobol"});
    d.method = method == "oat" ? SweepMethod::Oat : method == "morris" ? SweepMethod::Morris : SweepMethod::Sobol;

    // The base scene as the cases see it before the varied keys: for OAT base values and key checks.
    YamlDocument scene = YamlDocument::fromString(sceneSourceText(d.baseScene), d.baseScene);
    scene.applyOverrides(d.sets);

    const YamlNode params = root.at("parameters", "the parameters to vary: NAME: {key, range or levels}");
    params.expectAnyMap();
    if (params.entries().empty()) params.failExpected("at least one parameter");
    for (const auto& [name, pn] : params.entries()) d.parameters.push_back(parseParameter(name, pn, d, method, scene));

    const YamlNode metrics = root.at("metrics", "NAME: path into metrics.json, e.g. velocity: metrics.speed.mean");
    metrics.expectAnyMap();
    if (metrics.entries().empty()) metrics.failExpected("at least one metric");
    for (const auto& [name, mn] : metrics.entries()) d.metrics.push_back({name, mn.asString()});

    if (auto rep = root.find("repeats")) {
        rep->expectMap({"seeds", "seed_key", "bed_key"});
        const YamlNode seeds = rep->at("seeds", "one random seed per repeat");
        seeds.expectSequence();
        if (seeds.size() < 1) seeds.failExpected("at least one seed");
        for (const YamlNode& s : seeds.items()) d.seeds.push_back(s.asUint64());
        d.seedKey = rep->requireString("seed_key", "the key of the random seed, e.g. particles.0.fill.seed");
        if (auto b = rep->optionalString("bed_key")) {
            d.bedKey = *b;
            const YAML::Node bed = nodeAt(scene.root().raw(), d.bedKey);
            if (!bed || !bed.IsScalar())
                rep->at("bed_key", "").fail("the base scene has no bed scene path at '" + d.bedKey + "'");
        } else {
            const YAML::Node s = nodeAt(scene.root().raw(), d.seedKey);
            if (!s || !s.IsScalar())
                rep->at("seed_key", "").fail("the base scene has no seed at '" + d.seedKey + "'");
        }
    }

    if (auto m = root.find("morris")) {
        if (d.method != SweepMethod::Morris) m->fail("a 'morris' block needs method: morris");
        m->expectMap({"trajectories", "levels", "candidates", "seed"});
        d.morrisTrajectories = m->requireInt("trajectories", "number of trajectories r", Range::atLeast(2));
        d.morrisLevels = m->requireInt("levels", "grid levels p (even)", Range::atLeast(2));
        if (d.morrisLevels % 2 != 0) m->at("levels", "").failExpected("an even number of levels");
        d.morrisCandidates = m->optionalInt("candidates", Range::atLeast(2)).value_or(d.morrisTrajectories);
        if (d.morrisCandidates < d.morrisTrajectories)
            m->at("candidates", "").failExpected("at least 'trajectories' candidates");
        d.designSeed = m->requireUint64("seed", "random seed of the design");
    } else if (d.method == SweepMethod::Morris) {
        root.fail("method morris needs a 'morris' block: {trajectories, levels, seed}");
    }
    if (auto s = root.find("sobol")) {
        if (d.method != SweepMethod::Sobol) s->fail("a 'sobol' block needs method: sobol");
        s->expectMap({"samples", "seed"});
        d.sobolSamples = s->requireInt("samples", "base sample size N (runs: N (k + 2))", Range::atLeast(2));
        d.designSeed = s->requireUint64("seed", "random seed of the design");
    } else if (d.method == SweepMethod::Sobol) {
        root.fail("method sobol needs a 'sobol' block: {samples, seed}");
    }
    if (auto t = root.optionalInt("case_threads", Range::atLeast(1))) d.caseThreads = *t;
    return d;
}

}  // namespace rasp

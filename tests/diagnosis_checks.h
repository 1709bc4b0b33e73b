#pragma once
// Checks shared by the diagnose tests (drop_test, flow_tracks, incline): reading one candidate of a
// diagnosis.json and requiring a held-out gain.
#include <doctest/doctest.h>

#include <string>

#include "sandbox/core/json.h"

namespace rasp::test {

/// The candidate entry of `cause` in a diagnosis (fails the test if there is none).
inline const rasp::Json& candidate(const rasp::Json& d, const std::string& cause) {
    for (const rasp::Json& c : d["candidates"])
        if (c["cause"].get<std::string>() == cause) return c;
    FAIL("no candidate " << cause);
    return d;
}

/// The extension reduces the held-out error, and the bootstrap interval of the reduction excludes 0.
inline void requireGain(const rasp::Json& d) {
    CHECK(d["gain"]["reduction"].get<double>() > 0);
    CHECK(d["gain"]["ci95"][0].get<double>() > 0);
}

}  // namespace rasp::test

#pragma once
// Hertz–Mindlin without rolling resistance (for comparison, and as Chung & Ooi's benchmarks define it).
#include "contact_models/hertz_mindlin_epsd2.h"

namespace rasp {

struct HertzMindlin {
    static constexpr const char* name = "hertz_mindlin";
    [[gnu::always_inline]] static inline ContactForce compute(const PairCoeffs& p, const ContactGeometry& g,
                                                              double dt, ContactHistory& h) {
        return hertzMindlinContact<false>(p, g, dt, h);
    }
};

}  // namespace rasp

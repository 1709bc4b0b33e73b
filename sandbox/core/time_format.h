#pragma once
// Durations as people read them in progress lines.
#include <cmath>
#include <cstdio>
#include <string>

namespace rasp {

/// "H:MM:SS" for a duration in seconds (progress lines' ETA); "--:--:--" if unknown.
inline std::string hms(double s) {
    if (!std::isfinite(s) || s < 0) return "--:--:--";
    const long t = long(s + 0.5);
    char b[32];
    std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    return b;
}

}  // namespace rasp

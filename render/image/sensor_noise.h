#pragma once
// Sensor noise for synthetic footage (the tracker's proof on known truth, docs/tracker.md): a rendered
// frame is ideal, a camera's is not. Per pixel and channel, value' = round(value + n), clamped to
// [0, 255], with n Gaussian of variance σ_read² + value / gain: read noise (signal-independent) plus the
// Gaussian approximation of photon shot noise, whose variance in grey levels is the signal over the
// conversion gain (grey levels per photo-electron, so shot variance = value / gain; e.g. EMVA 1288, the
// standard for camera characterisation, section 2). Seeded: the same image and seed give the same bytes.
#include <cstdint>

#include "render/image/image.h"

namespace rasp {

struct SensorNoise {
    double readSigma = 2.0;  ///< read noise σ [grey levels]
    double gain = 4.0;       ///< photo-electrons per grey level [e⁻/DN]; shot variance = value / gain [DN²]; 0 = none
};

/// Adds the noise in place. Normal deviates by Box–Muller from xoshiro256** (sandbox/stats/statistics.h).
void addSensorNoise(Image& image, const SensorNoise& noise, uint64_t seed);

}  // namespace rasp

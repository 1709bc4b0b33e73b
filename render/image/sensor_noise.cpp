#include "render/image/sensor_noise.h"

#include <algorithm>
#include <cmath>

#include "sandbox/stats/statistics.h"

namespace rasp {

void addSensorNoise(Image& image, const SensorNoise& noise, uint64_t seed) {
    Xoshiro256StarStar rng(seed);
    // Uniform in (0, 1]: the top 53 bits plus one, so log() never sees 0.
    auto uniform = [&]() { return (double(rng.next() >> 11) + 1.0) * (1.0 / 9007199254740992.0); };
    double spare = 0;
    bool haveSpare = false;
    auto normal = [&]() {
        if (haveSpare) {
            haveSpare = false;
            return spare;
        }
        const double r = std::sqrt(-2.0 * std::log(uniform()));
        const double a = 2.0 * 3.14159265358979323846 * uniform();
        spare = r * std::sin(a);
        haveSpare = true;
        return r * std::cos(a);
    };
    for (uint8_t& c : image.rgb) {
        const double v = c;
        const double var = noise.readSigma * noise.readSigma + (noise.gain > 0 ? v / noise.gain : 0.0);
        const double x = std::round(v + std::sqrt(var) * normal());
        c = uint8_t(std::clamp(x, 0.0, 255.0));
    }
}

}  // namespace rasp

#pragma once
// Virtual calibration experiments of the study (Riccobono et al., section 5.2), measured while a scene
// runs and reported in summary.json under "experiment":
//  - drop test: restitution e = v'/v of the first bounce (Mangwandi et al. 2007 definition, as the study);
//  - inclined plane: the tilt angle θ at incipient motion of a clump (a plate with three glued
//    particles) on a slowly tilting tool plate, μ = tan θ.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sandbox/engine/simulation.h"

namespace rasp {

class Experiment {
public:
    virtual ~Experiment() = default;
    virtual void afterStep(const Simulation& sim) = 0;
    /// True once the measurement is complete (the run may stop early).
    virtual bool finished() const = 0;
    /// True if nothing after the measurement is of interest, so the run ends once finished().
    virtual bool endsRunWhenFinished() const { return false; }
    virtual std::string kind() const = 0;
    /// Named results (SI units; names carry units where not SI).
    virtual std::vector<std::pair<std::string, double>> results() const = 0;
    virtual std::string saveState() const = 0;
    virtual void loadState(const std::string& blob) = 0;
};

/// The experiment the scene asks for, or null. Throws InputError for unknown particle/tool/clump names.
std::unique_ptr<Experiment> makeExperiment(const Simulation& sim);

}  // namespace rasp

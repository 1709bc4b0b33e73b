#include "sandbox/diagnose/diagnose_command.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sandbox/core/atomic_file.h"
#include "sandbox/diagnose/drop_diagnosis.h"
#include "sandbox/core/errors.h"
#include "sandbox/diagnose/flow_diagnosis.h"
#include "sandbox/diagnose/incline_diagnosis.h"
#include "sandbox/diagnose/measurement.h"
#include "sandbox/output/plot_script.h"

namespace rasp {

namespace {

std::string fmt(double v, const char* f = "%.4g") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

/// diagnosis.md: the verdict, the evidence table and the plots.
std::string markdown(const Json& d) {
    std::ostringstream o;
    const Json& b = d["baseline"];
    const Json& g = d["gain"];
    o << "# Diagnosis: " << d["kind"].get<std::string>() << "\n\n";
    o << "Measurement `" << d["measurement"].get<std::string>() << "`, baseline scene `" << d["scene"].get<std::string>()
      << "`, data `" << d["data"].get<std::string>() << "`.\n\n";
    o << "**Verdict: `" << d["verdict"].get<std::string>() << "`** — " << d["verdict_reason"].get<std::string>() << ".\n\n";
    // Residual unit: µm for tracked positions; degrees for incline angle data (kind incline).
    const bool deg = d.contains("residual_unit") && d["residual_unit"].get<std::string>() == "deg";
    const double scale = deg ? 1.0 : 1e6;
    const char* unit = deg ? "°" : "µm";
    const std::string kind = d["kind"].get<std::string>();
    const bool flow = kind == "flow_tracks";
    if (deg)
        o << "Angle noise σ = " << fmt(d["noise_deg"].get<double>(), "%.3f") << "° (" << d["noise_source"].get<std::string>()
          << "; the pooled spread of repeated trials is " << fmt(d["noise_estimated_deg"].get<double>(), "%.3f") << "°).\n\n";
    else
        o << "Tracker noise σ = " << fmt(d["noise_m"].get<double>() * 1e6, "%.2f") << " µm (" << d["noise_source"].get<std::string>()
          << (flow ? "; the estimate from third differences is " : "; the estimate from second differences is ")
          << fmt(d["noise_estimated_m"].get<double>() * 1e6, "%.2f") << " µm).\n\n";
    o << "Baseline: rmse " << fmt(b["rmse"].get<double>() * scale, "%.3g") << " " << unit << ", χ²/dof = "
      << fmt(b["chi2_per_dof"].get<double>(), "%.3f") << " over " << fmt(b["dof"].get<double>(), "%.0f")
      << " degrees of freedom (consistent with the noise if χ² ≤ " << fmt(b["chi2_quantile_0999"].get<double>(), "%.1f")
      << ", the 0.999 quantile).\n\n";
    const char* series = kind == "drop_test" ? "drops" : flow ? "tracks" : "trials";
    if (flow)
        o << "Particle: radius " << fmt(d["particle"]["radius"].get<double>() * 1e3, "%.4g") << " mm, "
          << d["particle"]["material"].get<std::string>() << ", mass " << fmt(d["particle"]["mass"].get<double>(), "%.4g")
          << " kg; measured: " << d["measured_coordinates"].get<std::string>() << ". Per track its start position and "
          << "velocity are fitted for every model (" << fmt(b["nuisance_parameters_per_track"].get<double>(), "%.0f")
          << " numbers, counted in the degrees of freedom). Flight-step error of the simulator (first order "
          << "with drag, from a run at half the step): rms " << fmt(d["simulator_numerical_rms_m"].get<double>() * 1e6, "%.3f")
          << " µm.\n\n";
    o << "Fitted on " << series << " " << d["split"]["train"].dump() << ", judged on held-out " << series << " "
      << d["split"]["heldout"].dump() << ".\n\n";
    o << "| cause | parameters (± 1σ) | training χ²/dof | ΔBIC vs baseline | held-out rmse [" << unit
      << "] | held-out χ²/dof |\n";
    o << "|---|---|---|---|---|---|\n";
    o << "| baseline | – | – | 0 | – | " << fmt(b["heldout_chi2_per_dof"].get<double>(), "%.3f") << " |\n";
    for (const Json& c : d["candidates"]) {
        std::string ps;
        for (const auto& [k, v] : c["parameters"].items()) {
            if (!ps.empty()) ps += ", ";
            ps += k + " = " + fmt(v.get<double>());
            if (const Json* s = findMember(c["uncertainty_1sigma"], k)) ps += " ± " + fmt(s->get<double>(), "%.2g");
        }
        o << "| " << c["cause"].get<std::string>() << " | " << ps << " | " << fmt(c["train_chi2_per_dof"].get<double>(), "%.3f")
          << " | " << fmt(c["delta_bic_vs_baseline"].get<double>(), "%.1f") << " | "
          << fmt(c["heldout_rmse"].get<double>() * scale, "%.3g") << " | " << fmt(c["heldout_chi2_per_dof"].get<double>(), "%.3f")
          << " |\n";
    }
    o << "\nHeld-out gain of `" << g["model"].get<std::string>() << "`: rmse " << fmt(g["heldout_rmse_baseline"].get<double>() * scale, "%.3g")
      << " " << unit << " → " << fmt(g["heldout_rmse_extended"].get<double>() * scale, "%.3g") << " " << unit << ", reduction "
      << fmt(100 * g["reduction"].get<double>(), "%.1f") << " % (95 % CI " << fmt(100 * g["ci95"][0].get<double>(), "%.1f")
      << " … " << fmt(100 * g["ci95"][1].get<double>(), "%.1f") << " %, " << g["bootstrap"].get<std::string>() << ").\n\n";
    o << "Rules and equations: docs/diagnose.md. Wall time " << fmt(d["wall_time_s"].get<double>(), "%.1f") << " s on "
      << d["threads"].get<int64_t>() << " threads.\n\n";
    if (kind == "incline")
        o << "![data vs models](diagnosis_incline.png)\n\n![residuals](diagnosis_residuals.png)\n";
    else if (flow)
        o << "![data vs models](diagnosis_tracks.png)\n\n![residuals](diagnosis_residuals.png)\n\n"
          << "![deceleration along the velocity vs speed squared](diagnosis_deceleration.png)\n";
    else
        o << "![data vs models](diagnosis_tracks.png)\n\n![residuals](diagnosis_residuals.png)\n\n"
          << "![restitution vs impact speed](diagnosis_restitution.png)\n";
    return o.str();
}

}  // namespace

Json runDiagnosis(const DiagnoseOptions& opt) {
    const Measurement m = loadMeasurement(opt.measurementPath);
    DiagnoseSettings s;
    s.resamples = opt.resamples;
    s.seed = opt.seed;
    s.quiet = opt.quiet;
    Json d;
    switch (m.kind) {
        case Measurement::Kind::DropTest: d = diagnoseDropTest(m, s); break;
        case Measurement::Kind::Incline: d = diagnoseIncline(m, s); break;
        case Measurement::Kind::FlowTracks: d = diagnoseFlowTracks(m, s); break;
    }
    Json plotData = d["plot_data"];
    d.erase("plot_data");
    if (!opt.outDir.empty()) {
        ensureDirectory(opt.outDir);
        writeFileAtomic(opt.outDir + "/diagnosis_plot_data.json", plotData.dump() + "\n");
        writeFileAtomic(opt.outDir + "/diagnosis.json", dumpJson(d) + "\n");
        writeFileAtomic(opt.outDir + "/diagnosis.md", markdown(d));
        if (opt.plots) {
            if (const std::string failed = runPlotScript("plot_diagnose.py", {opt.outDir}, opt.quiet); !failed.empty())
                std::fprintf(stderr, "[diagnose] warning: plotting failed; diagnosis.json is complete. Run: %s\n",
                             failed.c_str());
        }
    }
    return d;
}

int diagnoseCommand(const DiagnoseOptions& opt) {
    const Json d = runDiagnosis(opt);
    std::printf("verdict: %s (%s)\n", d["verdict"].get<std::string>().c_str(), d["verdict_reason"].get<std::string>().c_str());
    if (!opt.outDir.empty()) std::printf("wrote %s/diagnosis.json and diagnosis.md\n", opt.outDir.c_str());
    return 0;
}

}  // namespace rasp

#include "sandbox/diagnose/diagnose_command.h"
#include "sandbox/core/json.h"

#include <cstdio>

#include "sandbox/core/atomic_file.h"
#include "sandbox/diagnose/diagnosis_driver.h"
#include "sandbox/diagnose/diagnosis_report.h"
#include "sandbox/diagnose/measurement.h"
#include "sandbox/output/plot_script.h"

namespace rasp {

Json runDiagnosis(const DiagnoseOptions& opt) {
    const Measurement m = loadMeasurement(opt.measurementPath);
    DiagnoseSettings s;
    s.resamples = opt.resamples;
    s.seed = opt.seed;
    s.quiet = opt.quiet;
    const DiagnosisKind* kind = findDiagnosisKind(m.kind);  // loadMeasurement accepts registered kinds only
    Json d = diagnose(*kind, m, s);
    Json plotData = d["plot_data"];
    d.erase("plot_data");
    if (!opt.outDir.empty()) {
        ensureDirectory(opt.outDir);
        writeFileAtomic(opt.outDir + "/diagnosis_plot_data.json", plotData.dump() + "\n");
        writeFileAtomic(opt.outDir + "/diagnosis.json", dumpJson(d) + "\n");
        writeFileAtomic(opt.outDir + "/diagnosis.md", diagnosisMarkdown(d, *kind));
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

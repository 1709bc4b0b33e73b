// The registry of diagnosis kinds (diagnosis_kind.h). Adding a kind: its file defines the function
// named here; declare it and add it to the list, one line each.
#include "sandbox/diagnose/diagnosis_kind.h"

namespace rasp {

const DiagnosisKind& dropTestKind();    // drop_diagnosis.cpp
const DiagnosisKind& inclineKind();     // incline_diagnosis.cpp
const DiagnosisKind& flowTracksKind();  // flow_diagnosis.cpp
const DiagnosisKind& obliqueImpactKind();  // oblique_diagnosis.cpp

namespace {
/// In the order the measurement file's `kind:` lists them.
const std::vector<const DiagnosisKind*>& kinds() {
    static const std::vector<const DiagnosisKind*> all = {
        &dropTestKind(),
        &inclineKind(),
        &flowTracksKind(),
        &obliqueImpactKind(),
    };
    return all;
}
}  // namespace

const DiagnosisKind* findDiagnosisKind(const std::string& name) {
    for (const DiagnosisKind* k : kinds())
        if (k->name == name) return k;
    return nullptr;
}

std::vector<std::string> diagnosisKindNames() {
    std::vector<std::string> out;
    for (const DiagnosisKind* k : kinds()) out.push_back(k->name);
    return out;
}

}  // namespace rasp

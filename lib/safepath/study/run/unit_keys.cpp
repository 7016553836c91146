#include "safepath/study/run/unit_keys.hpp"

namespace safepath::study {

// Versions before the keys were read from the describe() lists (issue 43), as
// their keys named them:
//   kernel_rmse v2: LAPACK linear algebra and incremental conditioning;
//     v3: the timing sidecar gained fit_evaluations; its regret rows ("regret
//     v2": safety-first scoring, A*'s endpoint cells, the arrival rule; v3:
//     the goal-capture manoeuvre).
//   paths v3: the GP behind the planned field on LAPACK; v4: RRT* ends at the
//     goal pose, LOS switching at the segment end, the sensitivity rows; v5:
//     K and its gradient by offset table; v6: A*'s endpoint cells, the arrival
//     rule; v7: the goal-capture manoeuvre; v8: paths_no_capture.csv.
//   survey_study v2: the leg-0 row, the straight baseline, corridor_sensed;
//     v3: the risk-aware plans.
// Then kernel_rmse 4, paths 9, survey_study 4: every setting in the key.
//   survey_study v5: the plan's posterior covariance, factor and draws on
//     OpenBLAS (issue 44; round-off).

namespace {

std::string key(const char* kind, int version, const std::string& settings, const CodeDefaults& code) {
  return std::string(kind) + " v" + std::to_string(version) + " " + settings + " code: " + core::settings_key_of(code);
}

}  // namespace

std::string kernel_units_key(const KernelStudyConfig& c, const CodeDefaults& code) {
  return key("kernel_rmse", kKernelUnitsVersion, core::settings_key_of(c), code);
}

std::string path_units_key(const PathStudyConfig& c, double turning_radius_m, const CodeDefaults& code) {
  return key("paths", kPathUnitsVersion, core::settings_key_of(c) + " turning_radius_m=" +
                                             core::format_number(turning_radius_m), code);
}

std::string survey_units_key(const SurveyStudyConfig& c, const CodeDefaults& code) {
  return key("survey_study", kSurveyUnitsVersion, core::settings_key_of(c), code);
}

std::string results_versions() {
  return "kernel_rmse " + std::to_string(kKernelUnitsVersion) + "\npaths " + std::to_string(kPathUnitsVersion) +
         "\nsurvey_study " + std::to_string(kSurveyUnitsVersion) + "\n";
}

}  // namespace safepath::study

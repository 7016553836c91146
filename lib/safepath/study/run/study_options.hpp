#pragma once
// The fields every study's options share (KernelStudyConfig, PathStudyConfig,
// SurveyStudyConfig), described once for their describe() lists
// (core/settings.hpp): which fields and seeds the units are named by, and
// where and how the run goes. Neither moves a number, so neither is in a key.
namespace safepath::study {

template <class V, class S>
void describe_study_common(V& v, S& c) {
  v.unit("scenarios", c.scenarios, "scenario ids or .asc/.json paths");
  v.place("scenario_dir", c.scenario_dir, "where the ids resolve");
  v.unit("seeds", c.seeds, "study seeds");
  v.unit("fields", c.fields, "realisations or fixed (the unit's truth hash names it)");
  v.place("out_dir", c.out_dir, "output folder");
  v.place("jobs", c.jobs, "units run in parallel");
  v.place("gp_threads", c.gp_threads, "OpenBLAS threads per unit (a sweep fixes it)");
  v.place("sweep", c.sweep, "one shard, a merge, or every unit");
}

}  // namespace safepath::study

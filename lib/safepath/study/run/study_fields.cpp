#include "safepath/study/run/study_fields.hpp"

#include "safepath/plan/cost_field.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/scenario/family.hpp"

namespace safepath::study {

std::vector<std::vector<scenario::Scenario>> load_study_fields(const std::vector<std::string>& specs,
                                                               const std::vector<std::uint64_t>& seeds,
                                                               const std::string& scenario_dir,
                                                               const std::function<bool(std::size_t)>& needed,
                                                               scenario::FieldMode mode, bool plans) {
  std::vector<std::vector<scenario::Scenario>> fields(specs.size());
  for (std::size_t si = 0; si < specs.size(); ++si) {
    fields[si].resize(seeds.size());
    if (!needed(si)) continue;
    const scenario::Scenario base = scenario::load_scenario(specs[si], scenario_dir);  // the .json read once
    for (std::size_t j = 0; j < seeds.size(); ++j)
      fields[si][j] = scenario::is_family(base.id)
                          ? scenario::realisation_of(base, scenario::realisation_for_seed(base.id, seeds[j], mode))
                          : base;
    if (!plans) continue;
    for (const scenario::Scenario& field : fields[si]) {
      if (&field != &fields[si].front() && field.realisation == fields[si].front().realisation) continue;  // the same field
      problem::rate_query(field, plan::cost_field(field.truth), {0, field.start, field.goal});
    }
  }
  return fields;
}

}  // namespace safepath::study

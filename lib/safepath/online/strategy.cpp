#include "safepath/online/strategy.hpp"

#include "safepath/core/error.hpp"

namespace safepath::online {

namespace {

struct Entry {
  StrategyInfo info;
  std::unique_ptr<SurveyStrategy> (*make)();
};

const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
#define SAFEPATH_STRATEGY(id, factory, stops, description) {{#id, description, stops}, &strategies::make_##factory},
#include "safepath/online/strategies.def"
#undef SAFEPATH_STRATEGY
  };
  return entries;
}

const Entry& find(const std::string& name, const std::string& flag) {
  for (const auto& e : registry())
    if (e.info.name == name) return e;
  std::string known;
  for (const auto& e : registry()) known += (known.empty() ? "" : ", ") + e.info.name;
  throw core::InputError(flag, "'" + name + "'", "one of the survey strategies: " + known);
}

}  // namespace

std::unique_ptr<SurveyStrategy> make_strategy(const std::string& name, const std::string& flag) {
  return find(name, flag).make();
}
const StrategyInfo& strategy_info(const std::string& name, const std::string& flag) { return find(name, flag).info; }

std::vector<std::string> strategy_names() {
  std::vector<std::string> out;
  for (const auto& e : registry()) out.push_back(e.info.name);
  return out;
}

std::vector<double> bin_variance(const SurveyView& view) {
  return view.belief.bin_variance(view.candidates.map, view.survey);
}

}  // namespace safepath::online

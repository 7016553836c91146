// The unit keys (study/run/unit_keys.hpp) read every option struct's one
// describe() list (core/settings.hpp). Two properties make a stale unit
// impossible to forget: each list names every field of its struct (counted
// from the struct itself by aggregate initialisation, so a field added without
// a line fails here), and changing any setting, nested ones included, changes
// the key of the study that uses it.
#include <gtest/gtest.h>

#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "safepath/core/settings.hpp"
#include "safepath/study/run/unit_keys.hpp"

namespace safepath::study {
namespace {

// Converts to any field type but an optional (whose own converting
// constructor would make the conversion ambiguous; it takes this one instead).
struct AnyField {
  template <class T, class = std::enable_if_t<!core::is_optional<T>::value>>
  operator T() const;
};

template <class T, class... A>
auto brace_initialisable(int) -> decltype(void(T{std::declval<A>()...}), std::true_type{});
template <class T, class... A>
std::false_type brace_initialisable(...);

template <class T, std::size_t... I>
constexpr bool initialisable_with(std::index_sequence<I...>) {
  return decltype(brace_initialisable<T, decltype((void)I, AnyField{})...>(0))::value;
}

// The number of fields of aggregate T: the most initialisers T{...} takes.
template <class T, std::size_t N = 40>
constexpr std::size_t field_count() {
  if constexpr (N == 0) {
    return 0;
  } else if constexpr (initialisable_with<T>(std::make_index_sequence<N>{})) {
    return N;
  } else {
    return field_count<T, N - 1>();
  }
}

template <class T>
std::size_t described_count() {
  core::FieldCounter c;
  const T defaults{};
  describe(c, defaults);
  return c.n;
}

// Changes the target-th setting (depth first through the groups) so that its
// text changes; `reached` says whether there was one.
class ChangeSetting {
 public:
  explicit ChangeSetting(std::size_t target) : target_(target) {}
  template <class T>
  void setting(const char* name, T& value, const char*) {
    if (seen_++ != target_) return;
    change(value);
    reached = prefix_ + name;
  }
  template <class T>
  void unit(const char*, T&, const char*) {}
  template <class T>
  void place(const char*, T&, const char*) {}
  template <class S>
  void group(const char* name, S& sub) {
    const std::string outer = prefix_;
    prefix_ += std::string(name) + ".";
    describe(*this, sub);
    prefix_ = outer;
  }
  std::string reached;

 private:
  template <class T>
  static void change(T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      v = !v;
    } else if constexpr (std::is_enum_v<T>) {
      v = static_cast<T>(static_cast<int>(v) == 0 ? 1 : 0);
    } else if constexpr (std::is_arithmetic_v<T>) {
      v = static_cast<T>(v < 0 ? v + 1 : v * 2 + 1);  // no fixed point (x * 2 + 1 has one at -1)
    } else if constexpr (std::is_same_v<T, std::string>) {
      v += "x";
    } else if constexpr (core::is_optional<T>::value) {
      if (v) v.reset(); else v.emplace();
    } else {
      using E = typename T::value_type;
      if constexpr (std::is_same_v<E, std::string>) v.push_back("x");
      else v.push_back(static_cast<E>(v.empty() ? 1 : v.back() * 2 + 1));
    }
  }
  std::size_t target_, seen_ = 0;
  std::string prefix_;
};

// Every setting of `config` (and of the code's defaults beside it) moves the
// key; the names of those that do not are returned.
template <class Config, class Key>
std::vector<std::string> settings_left_out(const Config& config, Key key) {
  std::vector<std::string> left_out;
  const std::string base = key(config, CodeDefaults{});
  for (std::size_t i = 0;; ++i) {
    Config c = config;
    ChangeSetting change(i);
    describe(change, c);
    if (change.reached.empty()) break;
    if (key(c, CodeDefaults{}) == base) left_out.push_back(change.reached);
  }
  for (std::size_t i = 0;; ++i) {
    CodeDefaults d;
    ChangeSetting change(i);
    describe(change, d);
    if (change.reached.empty()) break;
    if (key(config, d) == base) left_out.push_back("code " + change.reached);
  }
  return left_out;
}

TEST(DescribeLists, NameEveryFieldOfTheirStruct) {
  EXPECT_EQ(described_count<survey::SurveyConfig>(), field_count<survey::SurveyConfig>());
  EXPECT_EQ(described_count<gp::FitOptions>(), field_count<gp::FitOptions>());
  EXPECT_EQ(described_count<gp::VecchiaOptions>(), field_count<gp::VecchiaOptions>());
  EXPECT_EQ(described_count<gp::InferenceOptions>(), field_count<gp::InferenceOptions>());
  EXPECT_EQ(described_count<plan::PlannerSettings>(), field_count<plan::PlannerSettings>());
  EXPECT_EQ(described_count<vessel::ControlGains>(), field_count<vessel::ControlGains>());
  EXPECT_EQ(described_count<vessel::FollowOptions>(), field_count<vessel::FollowOptions>());
  EXPECT_EQ(described_count<problem::QueryRules>(), field_count<problem::QueryRules>());
  EXPECT_EQ(described_count<online::StoppingRule>(), field_count<online::StoppingRule>());
  EXPECT_EQ(described_count<RegretConfig>(), field_count<RegretConfig>());
  EXPECT_EQ(described_count<KernelStudyConfig>(), field_count<KernelStudyConfig>());
  EXPECT_EQ(described_count<PathStudyConfig>(), field_count<PathStudyConfig>());
  EXPECT_EQ(described_count<SurveyStudyConfig>(), field_count<SurveyStudyConfig>());
  EXPECT_EQ(described_count<gp::SurveyModelOptions>(), field_count<gp::SurveyModelOptions>());
  EXPECT_EQ(described_count<online::PosteriorOptions>(), field_count<online::PosteriorOptions>());
  EXPECT_EQ(described_count<plan::CostSettings>(), field_count<plan::CostSettings>());
  EXPECT_EQ(described_count<online::OnlineOptions>(), field_count<online::OnlineOptions>());
  EXPECT_EQ(described_count<CodeDefaults>(), field_count<CodeDefaults>());
}

TEST(DescribeLists, TheFieldCountSeesAFieldAdded) {
  // The counter itself: a struct of three, one of them an optional and one a
  // nested struct, and the same with one more field.
  struct Three {
    double a = 1;
    std::optional<vessel::ControlGains> b;
    survey::SurveyConfig c;
  };
  struct Four {
    double a = 1;
    std::optional<vessel::ControlGains> b;
    survey::SurveyConfig c;
    std::vector<std::string> d;
  };
  EXPECT_EQ(field_count<Three>(), 3u);
  EXPECT_EQ(field_count<Four>(), 4u);
}

TEST(UnitKeys, EverySettingOfTheKernelStudyMovesItsKey) {
  EXPECT_EQ(settings_left_out(KernelStudyConfig{},
                              [](const KernelStudyConfig& c, const CodeDefaults& d) { return kernel_units_key(c, d); }),
            std::vector<std::string>{});
}

TEST(UnitKeys, EverySettingOfThePathStudyMovesItsKey) {
  EXPECT_EQ(settings_left_out(PathStudyConfig{},
                              [](const PathStudyConfig& c, const CodeDefaults& d) { return path_units_key(c, 4.5, d); }),
            std::vector<std::string>{});
  EXPECT_NE(path_units_key(PathStudyConfig{}, 4.5), path_units_key(PathStudyConfig{}, 4.25));
}

TEST(UnitKeys, EverySettingOfTheSurveyStudyMovesItsKey) {
  EXPECT_EQ(settings_left_out(SurveyStudyConfig{},
                              [](const SurveyStudyConfig& c, const CodeDefaults& d) { return survey_units_key(c, d); }),
            std::vector<std::string>{});
}

// The names a list gives as unit or place fields: the fields the key leaves
// out. Pinned below, so that moving a setting there is a change of this test too.
class KeptOut {
 public:
  template <class T>
  void setting(const char*, const T&, const char*) {}
  template <class T>
  void unit(const char* name, const T&, const char*) { names.push_back(prefix_ + name); }
  template <class T>
  void place(const char* name, const T&, const char*) { names.push_back(prefix_ + name); }
  template <class S>
  void group(const char* name, const S& sub) {
    const std::string outer = prefix_;
    prefix_ += std::string(name) + ".";
    describe(*this, sub);
    prefix_ = outer;
  }
  std::vector<std::string> names;

 private:
  std::string prefix_;
};

template <class T>
std::vector<std::string> kept_out() {
  KeptOut k;
  const T defaults{};
  describe(k, defaults);
  return k.names;
}

TEST(UnitKeys, LeaveOutOnlyTheUnitsNamesAndThePlaceOfTheRun) {
  using V = std::vector<std::string>;
  EXPECT_EQ(kept_out<KernelStudyConfig>(), (V{"scenarios", "scenario_dir", "seeds", "fields", "out_dir", "jobs",
                                               "gp_threads", "sweep", "kernels", "survey.seed", "verbose"}));
  EXPECT_EQ(kept_out<PathStudyConfig>(), (V{"scenarios", "scenario_dir", "seeds", "fields", "out_dir", "jobs", "gp_threads",
                                             "sweep", "kernel", "alphas", "planners", "survey.seed"}));
  EXPECT_EQ(kept_out<SurveyStudyConfig>(), (V{"scenarios", "scenario_dir", "seeds", "fields", "out_dir", "jobs",
                                               "gp_threads", "sweep", "kernels", "strategies", "survey.seed"}));
  EXPECT_EQ(kept_out<CodeDefaults>(),
            (V{"planner.seed", "follow.start_position", "gp_model.seed", "gp_model.schedule", "gp_model.refit_memo",
               "online.strategy", "online.kernel", "online.survey.seed", "online.gp.seed", "online.gp.schedule",
               "online.gp.refit_memo", "online.posterior.seed", "online.seed"}));
}

TEST(UnitKeys, UnitAndPlaceFieldsLeaveTheKey) {
  // Each unit's own name carries its scenario, kernel and seed; where the run
  // writes and how many jobs it uses move no number.
  KernelStudyConfig c;
  const std::string base = kernel_units_key(c);
  c.scenarios = {"a"}, c.kernels = {"se"}, c.seeds = {7}, c.out_dir = "elsewhere", c.jobs = 2, c.verbose = true;
  EXPECT_EQ(kernel_units_key(c), base);
  PathStudyConfig p;
  const std::string path_base = path_units_key(p, 4.5);
  p.alphas = {0}, p.planners = {"astar"}, p.gp_threads = 1;
  EXPECT_EQ(path_units_key(p, 4.5), path_base);
}

TEST(UnitKeys, BeginWithTheKindAndItsResultsVersion) {
  EXPECT_EQ(kernel_units_key(KernelStudyConfig{}).rfind("kernel_rmse v" + std::to_string(kKernelUnitsVersion) + " ", 0), 0u);
  EXPECT_EQ(path_units_key(PathStudyConfig{}, 4.5).rfind("paths v" + std::to_string(kPathUnitsVersion) + " ", 0), 0u);
  EXPECT_EQ(survey_units_key(SurveyStudyConfig{}).rfind("survey_study v" + std::to_string(kSurveyUnitsVersion) + " ", 0), 0u);
  EXPECT_NE(kernel_units_key(KernelStudyConfig{}).find(" survey.bin_size_m=5"), std::string::npos);
  EXPECT_NE(kernel_units_key(KernelStudyConfig{}).find(" planner.goal_radius="), std::string::npos);
}

}  // namespace
}  // namespace safepath::study

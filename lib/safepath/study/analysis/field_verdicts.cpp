#include "safepath/study/analysis/field_verdicts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/study/report/markdown_table.hpp"

namespace safepath::study {

Rate rate_of(std::size_t k, std::size_t n) {
  Rate r{k, n, {}};
  if (n > 0) r.ci = clopper_pearson(k, n);
  return r;
}

std::string verdict_over_fields(const Rate& r, double boundary) {
  if (r.n == 0) return "not tested: no field the claim covers";
  if (r.ci.lower > boundary) return kHoldsOverFields;
  if (r.ci.upper < boundary) return kFailsOverFields;
  return kUndecided;
}

std::string format_rate(const Rate& r) {
  if (r.n == 0) return "–";
  std::ostringstream s;
  s << r.k << " of " << r.n << " (" << std::lround(100 * r.ci.lower) << "–" << std::lround(100 * r.ci.upper) << " %)";
  return s.str();
}

namespace {

struct Counts {
  std::size_t k = 0, n = 0;
  void add(bool holds) { k += holds, ++n; }
};

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::vector<FieldVerdict> judge_over_fields(const std::vector<FieldOutcome>& outcomes,
                                            const std::vector<std::string>& sub_bin) {
  std::vector<std::string> claims;
  for (const auto& o : outcomes)
    if (!contains(claims, o.claim)) claims.push_back(o.claim);
  std::vector<FieldVerdict> out;
  for (const auto& claim : claims) {
    Counts claimed, synthetic, real, exception, resolvable;
    std::map<std::string, Counts> by;
    FieldVerdict v;
    v.claim = claim;
    for (const auto& o : outcomes) {
      if (o.claim != claim) continue;
      if (!by.count(o.scenario)) v.order.push_back(o.scenario);
      by[o.scenario].add(o.holds);
      const bool family = scenario::is_family(o.scenario);  // synthetic, under either --fields mode
      if (o.role == FieldRole::Exception) {
        exception.add(o.holds);
        continue;
      }
      claimed.add(o.holds);
      (family ? synthetic : real).add(o.holds);
      if (!(family && contains(sub_bin, o.scenario))) resolvable.add(o.holds);
    }
    v.claimed = rate_of(claimed.k, claimed.n);
    v.synthetic = rate_of(synthetic.k, synthetic.n);
    v.real = rate_of(real.k, real.n);
    v.exception = rate_of(exception.k, exception.n);
    for (const auto& [s, c] : by) v.by_scenario[s] = rate_of(c.k, c.n);
    v.verdict = verdict_over_fields(v.claimed, kFieldBoundaries[0]);
    v.verdict_strict = verdict_over_fields(v.claimed, kFieldBoundaries[1]);
    v.verdict_resolvable = verdict_over_fields(rate_of(resolvable.k, resolvable.n), kFieldBoundaries[0]);
    out.push_back(v);
  }
  return out;
}

void write_field_verdicts(const std::string& tables_dir, const std::string& stem,
                          const std::vector<FieldOutcome>& outcomes, const std::vector<std::string>& sub_bin) {
  const std::vector<FieldVerdict> verdicts = judge_over_fields(outcomes, sub_bin);
  io::CsvWriter detail(tables_dir + "/" + stem + "_outcomes.csv", {"claim", "scenario", "field", "role", "holds"});
  for (const auto& o : outcomes)
    detail.row(o.claim, o.scenario, o.field, o.role == FieldRole::Claimed ? "claimed" : "exception", o.holds ? 1 : 0);
  detail.commit();

  io::CsvWriter csv(tables_dir + "/" + stem + ".csv",
                    {"claim", "verdict", "k", "n", "ci_lower", "ci_upper", "synthetic_k", "synthetic_n", "real_k",
                     "real_n", "exception_k", "exception_n", "verdict_strict", "verdict_resolvable"});
  std::ostringstream strict;  // the boundary as the stream prints a double ("0.8")
  strict << "at " << kFieldBoundaries[1];
  MarkdownTable md({"claim", "verdict over fields", "holds in (95 % CI)", "synthetic fields", "real fields",
                    "exception fields", "per family or field", strict.str(), "without sub-bin families"});
  for (const auto& v : verdicts) {
    csv.row(v.claim, v.verdict, static_cast<unsigned long>(v.claimed.k), static_cast<unsigned long>(v.claimed.n),
            v.claimed.ci.lower, v.claimed.ci.upper, static_cast<unsigned long>(v.synthetic.k),
            static_cast<unsigned long>(v.synthetic.n), static_cast<unsigned long>(v.real.k),
            static_cast<unsigned long>(v.real.n), static_cast<unsigned long>(v.exception.k),
            static_cast<unsigned long>(v.exception.n), v.verdict_strict, v.verdict_resolvable);
    std::string per;
    for (const auto& s : v.order) {
      const Rate& r = v.by_scenario.at(s);
      per += (per.empty() ? "" : ", ") + s + " " + std::to_string(r.k) + "/" + std::to_string(r.n);
    }
    auto mark = [&](const std::string& other) { return other == v.verdict ? std::string("same") : "**" + other + "**"; };
    md.row({v.claim, v.verdict, format_rate(v.claimed), format_rate(v.synthetic), format_rate(v.real),
            format_rate(v.exception), per, mark(v.verdict_strict), mark(v.verdict_resolvable)});
  }
  csv.commit();
  core::write_file_atomically(tables_dir + "/" + stem + ".md", md.str());
}

}  // namespace safepath::study

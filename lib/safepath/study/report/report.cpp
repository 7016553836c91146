#include "safepath/plan/path_objective.hpp"
#include "safepath/study/report/claims_tables.hpp"
#include "safepath/study/report/report.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include "safepath/study/schema/paths.hpp"

namespace safepath::study {

namespace fs = std::filesystem;

namespace {

// The headline alpha as the captions and texts print it ("0.75").
std::string headline_alpha() { return alpha_label(paper::kHeadlineAlpha); }

class Report {
 public:
  explicit Report(std::string dir) : dir_(std::move(dir)) {}

  void heading(int level, const std::string& text) { md_ << "\n" << std::string(level, '#') << " " << text << "\n\n"; }
  void text(const std::string& t) { md_ << t << "\n\n"; }

  // A figure if it exists, else a line saying which stage would make it.
  void figure(const std::string& rel, const std::string& caption) {
    if (fs::exists(dir_ + "/" + rel)) md_ << "![" << caption << "](" << rel << ")\n\n*" << caption << "*\n\n";
    else md_ << "> Missing: `" << rel << "` (" << caption << ") was not produced by this run.\n\n";
  }

  // A markdown table written by a study, embedded as it is, less a leading
  // `skip` the report has already shown (e.g. a second table's preamble).
  void table(const std::string& rel, const std::string& missing_note, const std::string& skip = "") {
    std::ifstream in(dir_ + "/" + rel);
    if (!in) {
      md_ << "> Missing: `" << rel << "` (" << missing_note << ").\n\n";
      return;
    }
    std::ostringstream text;
    text << in.rdbuf();
    std::string t = text.str();
    if (!skip.empty() && t.compare(0, skip.size(), skip) == 0) t.erase(0, skip.size());
    md_ << t << "\n";
  }

  bool exists(const std::string& rel) const { return fs::exists(dir_ + "/" + rel); }
  std::string path(const std::string& rel) const { return dir_ + "/" + rel; }
  void write() { core::write_file_atomically(dir_ + "/REPORT.md", md_.str()); }
  std::ostringstream& raw() { return md_; }

 private:
  std::string dir_;
  std::ostringstream md_;
};

// Section 6's legend: the planners of this run (data/planners.csv, in the
// figures' order and colours) with the registry's description of each.
void planners_text(Report& r) {
  const char* planned[] = {"blue", "red", "green", "orange", "grey"};
  const char* executed[] = {"yellow", "purple", "teal", "pink", "light grey"};
  namespace col = schema::planners;
  std::vector<std::vector<std::string>> rows;  // [planner, title]
  if (r.exists("data/planners.csv")) {
    const io::SchemaTable t = io::read_schema_csv(r.path("data/planners.csv"), col::schema());
    for (std::size_t i = 0; i < t.size(); ++i) rows.push_back({t.text(i, col::planner), t.text(i, col::title)});
  }
  if (rows.empty())
    for (const char* p : {paper::kAStar, paper::kRrtStar}) rows.push_back({p, plan::planner_title(p)});
  std::ostringstream t;
  t << "Planned paths and the paths the vessel simulator executed when following them; complexity on the "
       "GP-predicted field, as the paper. The planners (bars and paths: planned colour / executed colour):\n\n";
  const auto names = plan::planner_names();
  for (std::size_t i = 0; i < rows.size() && rows[i].size() >= 2; ++i) {
    t << "- " << rows[i][1] << " (`" << rows[i][0] << "`, " << planned[i % 5] << " / " << executed[i % 5] << ")";
    if (std::find(names.begin(), names.end(), rows[i][0]) != names.end())
      t << ": " << plan::planner_description(rows[i][0]);
    t << "\n";
  }
  t << "\nThe paper has A* and RRT*. Informed RRT* is this suite's addition: RRT* with the same Dubins space, "
       "collision checks, objective, budget and goal rule (the cheapest tree state within 60 m of the goal joined "
       "to the goal pose by a Dubins curve), whose samples, once the goal disc is reached at cost c, come from the "
       "ellipse where a path could still cost less than c (an admissible bound: chord length times 1 + α · the "
       "least dilated complexity). When the best path costs about 1.5 times that bound on the start-to-goal chord or "
       "more, the ellipse covers the whole field and it samples as RRT* does.";
  r.text(t.str());
}

// One of the paper's six (a–f), whose figures every run draws; the others'
// (g, h, the real fields) are shown where the run drew them.
bool paper_scenario(const std::string& id) {
  const auto& six = paper::kScenarios;
  return std::find(six.begin(), six.end(), id) != six.end();
}

// The scenarios the report shows, in order: the families a–f, then every other
// scenario the run's manifest hashed (the real fields), whose figures are
// shown where the run drew them.
std::vector<std::string> scenario_ids(const std::string& dir) {
  std::vector<std::string> ids = paper::names(paper::kScenarios);
  std::ifstream in(dir + "/manifest.json");
  nlohmann::json m;
  try {
    if (in) in >> m;
  } catch (const std::exception&) {
    return ids;
  }
  if (m.contains("scenarios") && m["scenarios"].is_object())
    for (const auto& [id, v] : m["scenarios"].items())
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  return ids;
}

void provenance(Report& r, const std::string& dir) {
  std::ifstream in(dir + "/manifest.json");
  if (!in) {
    r.text("> Missing: `manifest.json`.");
    return;
  }
  nlohmann::json m;
  try {
    in >> m;
  } catch (const std::exception&) {
    r.text("> `manifest.json` could not be read.");
    return;
  }
  auto get = [&](const nlohmann::json& j, const char* key) -> std::string {
    if (!j.contains(key)) return "unknown";
    return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
  };
  MarkdownTable table({"item", "value"});
  const auto& git = m["git"];
  table.row({"git commit", "`" + get(git, "commit") + "`" +
                               (git.value("dirty", false) ? " (working tree had uncommitted changes)" : "")});
  table.row({"compiler", get(m["build"], "compiler")});
  table.row({"build type and flags", get(m["build"], "build_type") + ": `" + get(m["build"], "flags") + "`"});
  table.row({"CPU", get(m["machine"], "cpu") + ", " + get(m["machine"], "hardware_threads") + " hardware threads, " +
                        get(m["machine"], "memory_gib").substr(0, 5) + " GiB"});
  table.row({"system", get(m["machine"], "os") + " (" + get(m["machine"], "system") + ")"});
  if (m.contains("libraries") && m["libraries"].contains("debian"))
    for (auto& [pkg, v] : m["libraries"]["debian"].items()) table.row({pkg, v.get<std::string>()});
  table.row({"seeds", get(m, "seeds")});
  if (m.contains("scenarios") && m["scenarios"].is_object()) {
    std::string grids;
    for (auto& [id, sc] : m["scenarios"].items())
      grids += (grids.empty() ? "" : " ") + id + " `" + sc.value("truth_hash", "?") + "`";
    table.row({"truth grids (content hash)", grids});
  }
  // Each study's units: how many this run computed, how many it reused, and
  // the commits they were computed at (docs/design.md §4.6).
  const auto by_commit = [](const nlohmann::json& commits) {
    std::string s;
    for (auto& [c, n] : commits.items()) s += (s.empty() ? "" : ", ") + ("`" + c.substr(0, 12) + "` ") + n.dump();
    return s.empty() ? std::string("none") : s;
  };
  if (m.contains("units") && m["units"].is_array())
    for (const auto& u : m["units"]) {
      std::string cell = std::to_string(u.value("unit_files", 0)) + " files";
      if (u.contains("computed"))
        cell += "; computed in this run " + std::to_string(u["computed"].value("unit_files", 0)) + ", reused " +
                std::to_string(u["reused"].value("unit_files", 0)) + " (computed at: " +
                by_commit(u["reused"]["commits"]) + ")";
      else
        cell += " (computed at: " + by_commit(u.value("commits", nlohmann::json::object())) + ")";
      table.row({"units `" + u.value("dir", std::string("?")) + "`", cell});
    }
  if (m.contains("settings"))
    for (auto& [k, v] : m["settings"].items())
      table.row({"setting `" + k + "`", v.is_string() ? v.get<std::string>() : v.dump()});
  if (m.contains("stages"))
    for (const auto& s : m["stages"]) {
      std::string cell = s["wall_s"].dump() + " s";
      // A stage a partial rerun (scripts/reproduce --only) kept from the run that measured it.
      if (s.contains("carried_from"))
        cell += " (kept from the run at " + s["carried_from"].get<std::string>().substr(0, 7) + ")";
      table.row({"wall time: " + s.value("stage", std::string("?")), cell});
    }
  table.row({"wall time: total", get(m, "wall_s") + " s"});
  r.raw() << table.str() << "\n";
}

// Where a timing block came from, as "commit `abc`, run DATE": a table's first
// line (scripts/timing_table.py names both), or the context of
// data/timing.json for the figures drawn from it; "" if it names neither.
std::string timing_source(const Report& r, const std::string& rel) {
  std::ifstream in(r.path(rel));
  if (rel.size() > 5 && rel.compare(rel.size() - 5, 5, ".json") == 0) {
    try {
      const nlohmann::json ctx = nlohmann::json::parse(in).at("context");
      return "commit `" + ctx.value("safepath_git_commit", std::string("unknown")).substr(0, 12) + "`, run " +
             ctx.value("date", std::string("unknown"));
    } catch (const std::exception&) {
      return "";
    }
  }
  std::string line;
  std::getline(in, line);
  const auto c = line.find("commit `");
  if (c == std::string::npos) return "";
  const auto e = line.find('`', c + 8);
  std::string source = line.substr(c, e == std::string::npos ? std::string::npos : e + 1 - c);
  const auto d = line.find(", run ", c);
  if (d != std::string::npos) source += line.substr(d, line.find_first_of(". ", d + 6) - d);
  return source;
}

// The timing section's blocks and where each came from; a block is
// labelled with its source when they do not all share one.
struct TimingSources {
  std::vector<std::pair<std::string, std::string>> blocks;  // what, source
  bool mixed = false;
  std::string label(const std::string& source) const {
    return mixed ? "*From " + (source.empty() ? std::string("a run that recorded no commit") : source) + ".*" : "";
  }
};

TimingSources timing_sources(Report& r) {
  TimingSources t;
  const std::pair<const char*, const char*> parts[] = {{"data/timing.json", "the figures"},
                                                       {"tables/timing.md", "the Google Benchmark tables"},
                                                       {"tables/timing_vecchia.md", "the Vecchia whole-survey table"},
                                                       {"tables/compare.md", "the scikit-learn comparison"}};
  std::vector<std::string> commits;
  for (const auto& [rel, what] : parts) {
    if (!r.exists(rel)) continue;
    const std::string source = timing_source(r, rel);
    t.blocks.push_back({what, source});
    const std::string commit = source.substr(0, source.find(','));
    if (std::find(commits.begin(), commits.end(), commit) == commits.end()) commits.push_back(commit);
  }
  t.mixed = commits.size() > 1;
  if (t.blocks.empty()) return t;
  std::string text = t.mixed ? "This section's timing blocks come from " + std::to_string(commits.size()) +
                                   " different runs, not from one: "
                             : "This section's timing blocks come from one run: ";
  for (std::size_t i = 0; i < t.blocks.size(); ++i)
    text += (i ? "; " : "") + t.blocks[i].first + " from " +
            (t.blocks[i].second.empty() ? "a run that recorded no commit" : t.blocks[i].second);
  r.text(text + ". The studies of this report ran at the commit the provenance (section 15) names.");
  return t;
}

const std::string& source_of(const TimingSources& t, const std::string& what) {
  static const std::string none;
  for (const auto& b : t.blocks)
    if (b.first == what) return b.second;
  return none;
}

// The report's opening: what it is and where its data are.
void introduction(Report& r) {
  r.raw() << "# Planning safe paths through hazardous environments: reproduction report\n\n";
  r.text(
      "Generated by `scripts/reproduce` from nothing but the code and the committed scenarios. The paper's six "
      "HUGIN seabed-complexity data sets are not public: scenarios a–f are synthetic stand-ins "
      "(docs/design.md §4.1), so where a result differs from the paper's it is reported as found, not tuned "
      "towards. Section numbers follow the "
      "paper's figures. CSVs behind every figure are in `data/`, tables in `tables/`.");
}

// 1. The scenarios (paper Fig. 1)
void scenarios(Report& r) {
  r.heading(2, "1. The scenarios (paper Fig. 1)");
  r.figure("figures/scenarios.png", "Fig. 1: the six seabed-complexity scenarios (blue low, yellow high complexity)");
  r.text("Each of a–f is a seeded family (docs/design.md §4.1): the figure above is realisation 1 of each, the "
         "committed grid; study seed k runs on realisation k, so every seed is a new field of every family. e and "
         "f hold features finer than the survey's 5 m bins resolve on purpose (boulders of 1.5–4.5 m radius, "
         "ripples of 6–10 m wavelength); the verdicts over fields say where a verdict turns on them. The real "
         "fields are one fixed field each: their seeds change only the sonar noise, the refit half and the "
         "planners' samples.");
  if (r.exists("figures/realisations.png"))
    r.figure("figures/realisations.png", "The families' realisations this run used (a row per family, a column per seed)");
  if (r.exists("figures/real_fields.png"))
    r.figure("figures/real_fields.png", "The real fields: terrain ruggedness of public elevation rasters as seabed complexity");
  if (r.exists("figures/scenarios_beyond.png")) {
    r.text("Beyond the paper's six, two families carry obstacles across most paths, so that safety is at stake on "
           "most synthetic fields and not only in a, c and the real fields: g, rocks above the obstacle level "
           "scattered over a sediment plain (a moraine, a field of glacial erratics), and h, a wreck field (long "
           "hulls at random headings with debris and scour around them). The path and survey studies run on them "
           "beside a–f and the real fields; the GP studies stay on the paper's.");
    r.figure("figures/scenarios_beyond.png", "The obstacle-bearing families g and h (realisation 1)");
  }
}

// 2. GP kernels: RMSE during the lawnmower survey (paper Fig. 2 and appendix)
void kernel_rmse(Report& r) {
  r.heading(2, "2. GP kernels: RMSE during the lawnmower survey (paper Fig. 2 and appendix)");
  r.text("After each lawnmower turn the GP is updated (hyperparameters re-estimated after turn 1 and every 4th turn on "
         "a random half of the binned data, within ±200 % per update) and the whole field is predicted; RMSE is over "
         "every cell against the ground truth.");
  r.figure("figures/rmse_b.png", "Fig. 2: RMSE vs turn, all kernels, scenario b");
  const std::vector<std::string> ids = scenario_ids(r.path(""));
  for (const auto& s : ids)
    if (s != "b" && (paper_scenario(s) || r.exists("figures/rmse_" + s + ".png")))
      r.figure("figures/rmse_" + s + ".png",
               (paper_scenario(s) ? "Appendix: RMSE vs turn, scenario " : "RMSE vs turn, real field ") + s);
}

// 3. Extrapolation after 36 turns (paper Fig. 3)
void extrapolation(Report& r) {
  r.heading(2, "3. Extrapolation after 36 turns (paper Fig. 3)");
  const std::vector<std::string> ids = scenario_ids(r.path(""));
  r.figure("figures/extrapolation_b.png", "Fig. 3: predicted field after 36 turns, additive Matérn vs SE, beside the truth (scenario b)");
  for (const auto& s : ids)
    if (s != "b" && r.exists("figures/extrapolation_" + s + ".png"))
      r.figure("figures/extrapolation_" + s + ".png", "The same for scenario " + s);
}

// 4. Kernel ranking
void kernel_ranking(Report& r) {
  r.heading(2, "4. Kernel ranking");
  r.table("tables/kernel_ranking.md", "the kernel study did not run");
}

// 5. The choice of α (paper Fig. 4)
void alpha_choice(Report& r) {
  r.heading(2, "5. The choice of α (paper Fig. 4)");
  r.figure("figures/alpha.png", "Fig. 4: path length and mean/max complexity of the planned paths vs α");
}

// 6. Path cost, accumulated complexity and length (paper Figs. 5–7 and appendix)
void path_costs(Report& r) {
  r.heading(2, "6. Path cost, accumulated complexity and length (paper Figs. 5–7 and appendix)");
  planners_text(r);
  for (double alpha : paper::kAlphas) {
    const std::string a = alpha_label(alpha);
    r.heading(3, "α = " + a + (alpha == paper::kHeadlineAlpha ? " (the paper's main figures)" : " (appendix)"));
    r.figure(std::string("figures/bars_cost_a") + a + ".png", std::string("path cost g = l + αχ, α = ") + a);
    r.figure(std::string("figures/bars_complexity_gp_a") + a + ".png", std::string("accumulated complexity χ, α = ") + a);
    r.figure(std::string("figures/bars_length_m_a") + a + ".png", std::string("path length, α = ") + a);
  }
}

// 7. Planned and executed paths in scenario c (paper Fig. 8)
void executed_paths(Report& r) {
  r.heading(2, "7. Planned and executed paths in scenario c (paper Fig. 8)");
  r.figure("figures/paths_c.png", "Fig. 8: planned and executed paths, scenario c, α ∈ {0, 0.75, 2, 1000}");
}

// 8. Tables: cost, length and complexity for every α
void cost_tables(Report& r) {
  r.heading(2, "8. Tables: cost, length and complexity for every α");
  r.table("tables/paths.md", "the path study did not run");
}

// 9. The paper's claims beside this run
void claims(Report& r) {
  r.heading(2, "9. The paper's claims beside this run");
  r.text("Each claim as the paper states it, exceptions included, what this run measured on the means over seeds, "
         "and whether it holds here. \"Best\" and \"worst\" kernels are by mean RMSE over all recorded turns (the "
         "area under the RMSE curve). The seed columns judge the claim again on every seed alone: on how many seeds "
         "its main part holds and its stated exceptions are exceptions, its deciding margin over seeds, and a sign "
         "test of whether the seeds agree with the headline verdict more often than chance; each table's preamble "
         "defines them.");
  r.heading(3, "Kernel claims (K1–K4)");
  r.table("tables/kernel_claims.md", "the kernel study did not run");
  r.heading(3, "K3 and the nn kernel's inputs");
  r.text("nn's RMSE leaves [0, 1] because the paper's covNNone on raw metre coordinates extrapolates far into the "
         "part of the field the survey has not reached (docs/design.md §4.3, nn). K3 is judged again with nn rerun "
         "on inputs centred and scaled to the field, and with no ±200 % box on its refits; every other kernel's "
         "rows are the main run's.");
  r.table("tables/nn_sensitivity.md", "the nn sensitivity runs did not run");
  r.heading(3, "Planning claims (P1–P7)");
  r.table("tables/path_claims.md", "the path study did not run", claims_preamble());  // shown once, above
  r.heading(3, "Verdict robustness");
  r.text("Where the paper leaves a threshold or a term open (P1's slack, P4's \"clearly\", what counts as \"the "
         "Matérn kernels\", ...), the suite chose one reading; here each such claim is judged again, on the means "
         "over seeds and by the same code, under other defensible readings (docs/design.md §4.7). The headline "
         "reading is the one the tables above use; a claim whose verdict changes with the reading \"depends on the "
         "reading\". Gathered from every `tables/*_robustness.csv`.");
  if (const std::string t = robustness_markdown(r.path("tables")); !t.empty()) r.raw() << t << "\n";
  else r.text("> Missing: no `tables/*_robustness.csv` (the kernel and path studies did not run).");
  r.heading(3, "Verdicts over fields");
  r.text("The tables above judge each claim on the paper's six scenarios as a whole. Here each claim's rule is "
         "judged in every field on its own (docs/design.md §4.7): a family's realisation (one seed) or a real "
         "field (run once). *holds in* counts the fields the paper says the rule holds in (its "
         "exceptions apart). Fields of one family are not independent trials: outcomes cluster by family, so the "
         "95 % interval counts the clusters (each family, and each real raster: windows of one raster, such as "
         "the four ETOPO5 windows, are one cluster) as the independent units "
         "(Korn and Graubard's interval, docs/design.md §4.7); a family's own fields are independent draws and get "
         "a Clopper–Pearson interval. The verdict is **holds in most fields** when the whole interval lies above "
         "1/2, **does not hold** when below, **undecided** when it straddles 1/2, and **cannot be decided** when no "
         "outcome of so few fields or clusters could move it past 1/2 (five fields of one family never can). "
         "Two columns count the clusters otherwise: every window of a raster its own cluster, and the earlier "
         "reading, every field an independent trial (pooled Clopper–Pearson), too narrow where fields cluster. "
         "*exception fields* counts, in the paper's exception scenarios, the fields where the rule holds anyway. "
         "Two more judge again at a boundary of 0.8 (\"nearly always\") and without the sub-bin "
         "families e and f (\"same\": the verdict does not change; a bold verdict: it does). P3 speaks only of "
         "the families, P4 only of family c, K4 leaves d out. P1 and P2 are statements about the mean trade-off "
         "curve (paper Fig. 4): the paper's verdict on the mean curve is the planning claims table's above; their "
         "rows here are the suite's own, stricter reading, the rule applied to each field's own curve.");
  // The three studies' tables over fields, each with what its absence means.
  const std::pair<const char*, const char*> over_fields[] = {
      {"kernel", "the kernel study did not run"},
      {"path", "the path study did not run"},
      {"regret", "the kernel study ran without the regret study"}};
  for (const auto& [study, missing] : over_fields) r.table(std::string("tables/") + study + "_fields.md", missing);
  if (r.exists("figures/interval_width.png"))
    r.figure("figures/interval_width.png",
             "What more clusters would buy: each claim's 95 % interval width over fields against the number of "
             "clusters, drawn with replacement from its own clusters (100 draws a size; the dot is the run's)");
  r.text("The verdicts over fields under every reading the robustness table above judges the means under (K2's "
         "Matérn kernels, K3's nn on centred inputs and without a refit box, K4's early turns, P1's slack, P4's "
         "\"clearly\", P5 and P7's gap, P5–P7 without the "
         "goal-capture manoeuvre, R1's ties and where no plan ranks): the fields' outcomes recomputed under each "
         "reading and judged as above (sub-bin families kept). A claim whose verdict over fields changes with the "
         "reading \"depends on the reading\".");
  const std::pair<const char*, const char*> readings[] = {
      {"kernel", "the kernel study did not run"},
      {"nn", "the nn sensitivity runs did not run"},
      {"path", "the path study did not run"},
      {"regret", "the kernel study ran without the regret study"}};
  for (const auto& [study, missing] : readings)
    r.table(std::string("tables/") + study + "_fields_readings.md", missing);
}

// 10. Sensitivity: executed vs planned under other hulls, switching rules and dilation
void sensitivity(Report& r) {
  r.heading(2, "10. Sensitivity: executed vs planned under other hulls, switching rules and dilation");
  r.text("The paper does not give its vessel or its waypoint-switching rule, yet both decide how executed paths "
         "differ from planned ones (P5–P7). At α = " + headline_alpha() + " every plan is therefore followed again with the LOS "
         "acceptance distance R ∈ {0, 5, 10} m (a segment is left once the along-track distance left on it is at "
         "most R; R = 0, the default, switches when the progress passes its end) by the same Mariner Froude-scaled to "
         "6, 12 and 24 m (the Dubins planners replan with each hull's own Dubins radius), and once more planned on the undilated GP "
         "field. Bars: executed minus planned in % of planned, the mean over scenarios per seed, then the mean over "
         "seeds; error bars span the seeds.");
  r.figure("figures/sensitivity.png", "Executed − planned length and cost (%) for each hull length / acceptance distance, "
           "and the share of runs that reached the goal (labels: reached / runs)");
  r.table("tables/sensitivity.md", "the path study ran without its sensitivity settings");
  r.text("Every executed run arrives or says why: how the runs of the path study ended, per scenario and planner, "
         "with the goal-capture manoeuvre (docs/design.md §4.5) and without it.");
  r.table("tables/path_arrivals.md", "the path study did not run");

  r.heading(3, "10.1 Many queries a field, beside the straight line and the plan with no data (beyond the paper)");
  r.text("One corner-to-corner query a field is often solved by the straight line. Each field therefore carries "
         "start-goal queries labelled by what the straight line misses (docs/design.md §4.1, Queries); the path "
         "study plans the first of them on the GP field after the full survey with every planner, the vessel "
         "follows, and each plan, track and baseline is scored on the truth, safety first. The hard queries "
         "(the straight line not good) are where a method can fail.");
  r.table("tables/path_queries.md", "the path study ran without its queries (--queries 0)");
}

// 11. From model error to path safety (beyond the paper)
void regret(Report& r) {
  r.heading(2, "11. From model error to path safety (beyond the paper)");
  const std::vector<std::string> ids = scenario_ids(r.path(""));
  r.text("The paper picks a kernel by RMSE and then plans with it. Here every kernel's GP field at survey checkpoints "
         "is planned on (A*, every α; the path study's dilation and obstacle threshold), the vessel follows the plan, "
         "and both are scored on the ground truth against the oracle, the same planner on the truth itself, safety "
         "first: a plan through a truth obstacle is unsafe (a rate and metres, never a cheaper cost), and the regret "
         "of a safe plan is measured with the objective its planner minimised, on the dilated truth.");
  for (const auto& s : ids)
    if (paper_scenario(s) || r.exists("figures/regret_" + s + ".png"))
      r.figure("figures/regret_" + s + ".png",
               "Relative regret of the safe planned paths and the rate of unsafe plans vs survey turn, scenario " + s +
                   " (A*, α = " + headline_alpha() + "; band: min–max over seeds; gaps: no seed's plan was safe)");
  r.figure("figures/unsafe.png", "Metres the vessel drove through ground-truth obstacles vs survey turn (A*, α = " + headline_alpha() + ")");
  r.table("tables/kernel_regret.md", "the kernel study ran without the regret study");
  r.text("The same over each field's queries (docs/design.md §4.1, Queries): A* at α = " + headline_alpha() +
         " on every kernel's field, beside the straight line and the plan with no data, over all queries and over "
         "the hard ones (where the straight line is not good).");
  r.table("tables/kernel_regret_queries.md", "the regret study ran without its queries");
  if (r.exists("figures/regret_risk.png"))
    r.figure("figures/regret_risk.png",
             "Risk-aware plans (docs/design.md §4.4): A* on μ + κσ after the full survey, hard queries: share safe on the "
             "truth and median regret of the safe plans against κ (0: the plan on the mean)");
  r.table("tables/regret_claims.md", "the kernel study ran without the regret study", claims_preamble());
}

// 12. Beyond the 5 m bins: a Vecchia GP on every sonar sample (beyond the paper)
void vecchia(Report& r) {
  r.heading(2, "12. Beyond the 5 m bins: a Vecchia GP on every sonar sample (beyond the paper)");
  r.text("The paper bins the sonar samples into 5 m cells so that an exact GP fits; the bin means then differ from "
         "the cells they cover, a floor under the late-turn RMSE. Here the same surveys are modelled with the Vecchia "
         "approximation (each observation conditioned on its m = 30 nearest earlier ones under the max-min ordering, "
         "predictions on the 30 nearest observations; `lib/safepath/gp/vecchia/vecchia.hpp`), on every sample (about 270 000 in a "
         "256 m scenario) and on 1 m bins, with the paper's refit schedule and box. One seed; RMSE every fourth turn.");
  for (const auto& s : scenario_ids(r.path("")))
    if (r.exists("figures/vecchia_rmse_" + s + ".png"))
      r.figure("figures/vecchia_rmse_" + s + ".png",
               "RMSE vs turn, exact GP on bins beside Vecchia on 1 m bins and every sample, scenario " + s);
  r.figure("figures/vecchia_cost.png", "Final RMSE against the GP's seconds per survey, every scenario and kernel");
  r.table("tables/vecchia.md", "the Vecchia study did not run");
  r.text("How close Vecchia comes to the exact GP as m grows, on the complete 5 m-binned survey of scenario b at the "
         "exact GP's estimated hyperparameters (NLML error relative to the exact NLML; RMSE of the predicted grid "
         "against the truth, relative to the exact GP's; the time of one NLML + gradient):");
  r.table("tables/vecchia_convergence.md", "the Vecchia study did not run");
}

// 13. An online survey that stops when the safe path is known (beyond the paper)
void online_survey(Report& r) {
  r.heading(2, "13. An online survey that stops when the safe path is known (beyond the paper)");
  r.text("The paper surveys the whole field with the lawnmower and then plans. Here the AUV is steered online "
         "(docs/design.md §4.11): after every leg the GP is updated, A* plans on its mean (α = " + headline_alpha() + ", dilated " +
         io::format_number(plan::kDilationRadiusM) + " m, obstacles above " +
         io::format_number(plan::kObstacleThreshold) +
         "), and the survey stops once the plan's posterior probability of entering an obstacle "
         "within the dilation radius is below ε and its relative cost spread is below δ (joint posterior draws "
         "along the plan's corridor). `variance` flies the leg whose sonar swath holds the most posterior variance per "
         "metre flown, the classic informative-path-planning baseline; `path_aware` the leg whose swath holds the most "
         "risk to the current plan; `lawnmower_stop` the paper's legs under the same rule. Legs are straight, "
         "40–160 m, of 16 headings; transits are flown and counted. Every plan is scored on the truth as in "
         "section 11, safety first: a plan through the dilated truth's obstacles has no finite regret. Each strategy "
         "is flown past its stop to half the full lawnmower's distance, so every other stopping rule is read off the "
         "same traces (the sensitivity table).");
  r.figure("figures/survey_tracks.png", "Legs flown up to the stop and the plan there, two fields");
  r.figure("figures/survey_curves.png",
           "Against the survey distance: relative regret (median and quartiles over fields; a failed plan is off the "
           "top), the share of fields with a good plan, and the share whose plan crosses a truth obstacle");
  r.figure("figures/survey_saved.png", "Survey distance at each strategy's stop, per field (filled: a good plan there)");
  r.figure("figures/survey_calibration.png",
           "The rule's stated probability of entering an obstacle against the share of plans that did, at the stops "
           "and at every leg (labels: plans in the bin)");
  r.table("tables/survey_study.md", "the online survey study did not run");
  if (r.exists("tables/survey_study_cost.md")) r.table("tables/survey_study_cost.md", "");
}

// 14. Timing
void timing(Report& r) {
  r.heading(2, "14. Timing");
  const TimingSources sources = timing_sources(r);
  if (r.exists("figures/timing_gp.png") || r.exists("figures/timing_planners.png")) {
    if (sources.mixed) r.text(sources.label(source_of(sources, "the figures")));
    r.figure("figures/timing_gp.png",
             "GP: NLML + gradient and covariance time vs n per kernel (log-log, fitted exponents), Cholesky vs "
             "matrix-multiply GFLOP/s, grid prediction");
    r.figure("figures/timing_planners.png", "Planner and simulator times");
    if (r.exists("figures/timing_vecchia.png") && sources.mixed)
      r.text("*From a `SAFEPATH_TIMING_LARGE=1` run, not necessarily the one above: the figure records no commit "
             "(the Vecchia whole-survey table below names its run's).*");
    if (r.exists("figures/timing_vecchia.png"))
      r.figure("figures/timing_vecchia.png",
               "Vecchia GP: time per sample vs samples, surveys of a 1024 m field (SAFEPATH_TIMING_LARGE=1)");
  } else {
    r.text("Timing figures are produced by `make timing` (Google Benchmark, `bench/timing`); this run did not include them. "
           "Stage wall times are in the provenance below.");
  }
  if (sources.mixed && r.exists("tables/timing.md")) r.text(sources.label(source_of(sources, "the Google Benchmark tables")));
  r.table("tables/timing.md", "no timing table in this run");
  if (r.exists("tables/timing_vecchia.md")) {
    if (sources.mixed) r.text(sources.label(source_of(sources, "the Vecchia whole-survey table")));
    r.text("The Vecchia GP on whole surveys, with the exact GP at n = 4000 in the same run "
           "(`SAFEPATH_TIMING_LARGE=1 scripts/timing --filter 'gp/vecchia/|gp/nlml_gradient/.*/4000/'`):");
    r.table("tables/timing_vecchia.md", "");
  }
  if (sources.mixed && r.exists("tables/compare.md")) r.text(sources.label(source_of(sources, "the scikit-learn comparison")));
  r.text("Side by side with scikit-learn (`make compare`, one run on one machine):");
  r.table("tables/compare.md", "no peer comparison in this run: `make compare` writes it");
}

}  // namespace

void write_report(const std::string& dir) {
  Report r(dir);
  introduction(r);
  scenarios(r);
  kernel_rmse(r);
  extrapolation(r);
  kernel_ranking(r);
  alpha_choice(r);
  path_costs(r);
  executed_paths(r);
  cost_tables(r);
  claims(r);
  sensitivity(r);
  regret(r);
  vecchia(r);
  online_survey(r);
  timing(r);
  r.heading(2, "15. Provenance");
  provenance(r, dir);
  r.write();
}

}  // namespace safepath::study

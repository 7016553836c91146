#include "study/claims.hpp"

#include <algorithm>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"

namespace safepath::study {

void write_claims(const std::string& tables_dir, const std::string& stem, const std::vector<ClaimCheck>& claims) {
  // The suite's CSVs are unquoted, so cells must not hold commas.
  auto nocomma = [](std::string s) {
    std::replace(s.begin(), s.end(), ',', ';');
    return s;
  };
  io::CsvWriter csv(tables_dir + "/" + stem + ".csv", {"claim", "paper", "found", "verdict"});
  std::ostringstream md;
  md << "| claim | the paper | this run | verdict |\n|---|---|---|---|\n";
  for (const auto& c : claims) {
    csv.row(c.id, nocomma(c.paper), nocomma(c.found), nocomma(c.verdict));
    md << "| " << c.id << " | " << c.paper << " | " << (c.found.empty() ? "–" : c.found) << " | " << c.verdict << " |\n";
  }
  csv.commit();
  io::write_file_atomically(tables_dir + "/" + stem + ".md", md.str());
}

}  // namespace safepath::study

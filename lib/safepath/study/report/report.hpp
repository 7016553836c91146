#pragma once
// REPORT.md: every figure and table of the paper (docs/design.md §4.7) in the paper's
// order with captions, the claims beside what this run found, and the
// provenance from manifest.json. Reads what the pipeline wrote; a part that
// was not run is said to be missing rather than silently left out.
#include <string>

namespace safepath::study {

// `dir` is a reports folder (reports/ or reports/quick/) holding figures/,
// tables/, data/ and manifest.json; writes dir/REPORT.md atomically.
void write_report(const std::string& dir);

}  // namespace safepath::study

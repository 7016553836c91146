#pragma once
// Which code produced a result: the git commit of the checkout a program was
// built from and whether its tracked files differ from it. Unit records
// (unit_store.hpp) and the provenance manifest (app/manifest.hpp) both name it.
#include <string>

namespace safepath::core {

// The git commit of the checkout in `source_dir` and whether its tracked
// files differ from it (changes under reports/, which a reproduction run
// rewrites, do not count); commit "unknown" if git or the checkout is absent.
struct SourceRevision {
  std::string commit = "unknown";
  bool dirty = false;
};
SourceRevision source_revision(const std::string& source_dir);

// The standard output of a shell command (its first line only, unless
// `first_line_only` is false), or "" if the command failed; stderr is dropped.
std::string command_output(const std::string& cmd, bool first_line_only = true);

}  // namespace safepath::core

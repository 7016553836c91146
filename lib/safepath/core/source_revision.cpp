#include "safepath/core/source_revision.hpp"

#include <cstdio>

namespace safepath::core {

std::string command_output(const std::string& cmd, bool first_line_only) {
  std::string out;
  if (FILE* p = ::popen((cmd + " 2>/dev/null").c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (::pclose(p) != 0) return "";
  }
  if (first_line_only) {
    const auto nl = out.find('\n');
    if (nl != std::string::npos) out.resize(nl);
  }
  return out;
}

SourceRevision source_revision(const std::string& src) {
  SourceRevision r;
  const std::string commit = command_output("git -C '" + src + "' rev-parse HEAD");
  if (commit.empty()) return r;
  r.commit = commit;
  // reports/ is what a reproduction run rewrites; dirty means the code differed from the commit.
  r.dirty = !command_output("git -C '" + src + "' status --porcelain --untracked-files=no -- . ':(exclude)reports'", false)
                 .empty();
  return r;
}

}  // namespace safepath::core

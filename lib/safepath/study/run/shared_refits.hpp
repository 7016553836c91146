#pragma once
// Where the kernel and path studies, writing into one out_dir, keep the refits
// they share (gp/fit/refit_memo.hpp): the kernel study writes them, the path
// study reads them.
#include <string>

namespace safepath::study {

inline std::string refit_memo_dir(const std::string& out_dir) { return out_dir + "/units/refits"; }

}  // namespace safepath::study

#pragma once
// Kernels by name, and by expression. The suite's own list lives in
// kernels.def; a program that links the library can add kernels of its own
// with register_kernel / register_leaf.
//
// A kernel spec is one of
//   * a registered name: "matern3", "matern_add" (exactly the kernel of that
//     name, sf included);
//   * an expression over them: "sum(scale(matern3),scale(matern5))",
//     "prod(scale(se),matern1)", with sum(a,b) and prod(a,b) taking two
//     kernels and scale(a) multiplying one by a signal variance sf^2. Inside
//     an expression a leaf's name means its unit-variance form (kernels.def
//     SAFEPATH_GP_LEAF), so scale(matern3) is the registered matern3, and a
//     name without a unit form (matern_add) means the registered kernel;
//   * the file-safe spelling of an expression: the same in prefix order joined
//     by '-' ("sum-scale-matern3-scale-matern5"), as it appears in CSV kernel
//     columns and in file names (no parentheses or commas; names never
//     contain '-'). Spaces around names and punctuation of the
//     parenthesised form are ignored.
// An expression's hyperparameters are its parts' in order (GPML covSum /
// covProd / covScale), a sum's or product's parts behind "k1." and "k2."
// (prod(scale(se),matern1): k1.log_ell, k1.log_sf, k2.log_ell).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "safepath/gp/kernel.hpp"

namespace safepath::gp {

// What the suite knows about a kernel besides the function itself.
struct KernelTraits {
  std::string label;         // in figures and tables; empty = the name
  int local_neighbours = 0;  // the kernel study's local-GP k (0 = exact GP)
};

struct KernelInfo {
  std::string name;        // file-safe: a registered name or "sum-scale-matern3-scale-matern5"
  std::string expression;  // canonical: a registered name or "sum(scale(matern3),scale(matern5))"
  std::string label;       // registered: its own; expressions: see below
  int local_neighbours = 0;
  std::string description;
};
// An expression's traits come from its leaves: the label joins theirs
// ("Matérn 3/2 + Matérn 5/2", "squared exponential × Matérn 1/2", a sum inside
// a product in parentheses; scale() leaves a label as it is), and the local-GP
// k is the largest of its parts' (a part that needs local prediction, such as
// nn, imposes it on the whole; 0 = exact).

// A fresh kernel at the initial hyperparameters (ell = 10 m, sf = 1). A bad
// spec throws core::InputError, one line, naming `where` (a flag such as
// "--kernels"), the offending character position and token, and what was
// expected there (an unknown name lists the known ones).
std::unique_ptr<Kernel> make_kernel(const std::string& spec, const std::string& where = "kernel");
KernelInfo kernel_info(const std::string& spec, const std::string& where = "kernel");
// The unit-variance leaf of a SAFEPATH_GP_LEAF / register_leaf kernel, for
// compositions in C++; InputError if `name` has none.
std::unique_ptr<Kernel> make_leaf(const std::string& name);
std::vector<std::string> kernel_names();
std::string kernel_description(const std::string& name);

// A flag's comma-separated list of specs, split at the commas outside
// parentheses ("se,sum(matern3,matern5)" is two kernels), each checked and
// given by its KernelInfo. Blank text = an empty list.
std::vector<std::string> split_kernel_list(const std::string& text, const std::string& flag);
std::vector<KernelInfo> parse_kernel_list(const std::string& text, const std::string& flag);

// The kernels as the tools' --list-kernels prints them, a CSV:
//   name,label,local_k,stationary,structure,hyperparameters
// structure: what the kernel is built of (Kernel::expression()) in the
// file-safe spelling, "scale-se", "sum-scale-matern3-scale-matern5";
// hyperparameters: its names, ';'-separated, in GPML order.
std::string kernels_csv(const std::vector<KernelInfo>& kernels);
std::vector<KernelInfo> registered_kernels();

// Adds a kernel under `name` (after the kernels.def ones, in call order), for
// every later make_kernel / kernel_names call. Meant for static registration
// in a program's own file:
//   static const bool registered = gp::register_kernel("rq", "...", &make_rq);
// Returns true; throws std::invalid_argument if the name is taken or not an
// identifier ([a-z0-9_]+, so it reads back in comma-separated flag lists and
// expressions; sum, prod and scale are reserved).
using KernelFactory = std::function<std::unique_ptr<Kernel>()>;
bool register_kernel(const std::string& name, const std::string& description, KernelFactory make,
                     KernelTraits traits = {});
// The same for a unit-variance leaf, like a SAFEPATH_GP_LEAF line: `name` is
// then scale(leaf), and expressions can use the leaf itself.
bool register_leaf(const std::string& name, const std::string& description, KernelFactory make_unit,
                   KernelTraits traits = {});

namespace kernels {
// The factories, one per kernels.def line (defined in kernels/<name>.cpp).
#define SAFEPATH_GP_LEAF(id, label, local_k, description) std::unique_ptr<Kernel> make_unit_##id();
#define SAFEPATH_GP_KERNEL(id, label, local_k, description) std::unique_ptr<Kernel> make_##id();
#include "safepath/gp/kernels.def"
#undef SAFEPATH_GP_LEAF
#undef SAFEPATH_GP_KERNEL
}  // namespace kernels

}  // namespace safepath::gp

#pragma once
// Kernels by name. The suite's own list lives in kernels.def; a program that
// links the library can add kernels of its own with register_kernel.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "safepath/gp/kernel.hpp"

namespace safepath::gp {

// A fresh kernel at the initial hyperparameters (ell = 10 m, sf = 1). An
// unknown name throws io::InputError listing the known names.
std::unique_ptr<Kernel> make_kernel(const std::string& name);
std::vector<std::string> kernel_names();
std::string kernel_description(const std::string& name);

// Adds a kernel under `name` (after the kernels.def ones, in call order), for
// every later make_kernel / kernel_names call. Meant for static registration
// in a program's own file:
//   static const bool registered = gp::register_kernel("rq", "...", &make_rq);
// Returns true; throws std::invalid_argument if the name is taken or not an
// identifier ([a-z0-9_]+, so it reads back in comma-separated flag lists).
using KernelFactory = std::function<std::unique_ptr<Kernel>()>;
bool register_kernel(const std::string& name, const std::string& description, KernelFactory make);

namespace kernels {
// The factories, one per kernels.def line (defined in kernels/<name>.cpp).
#define SAFEPATH_GP_KERNEL(id, description) std::unique_ptr<Kernel> make_##id();
#include "safepath/gp/kernels.def"
#undef SAFEPATH_GP_KERNEL
}  // namespace kernels

}  // namespace safepath::gp

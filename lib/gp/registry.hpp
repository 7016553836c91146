#pragma once
// Kernels by name (the list lives in kernels.def).
#include <memory>
#include <string>
#include <vector>

#include "gp/kernel.hpp"

namespace safepath::gp {

// A fresh kernel at the initial hyperparameters (ell = 10 m, sf = 1). An
// unknown name throws io::InputError listing the known names.
std::unique_ptr<Kernel> make_kernel(const std::string& name);
std::vector<std::string> kernel_names();
std::string kernel_description(const std::string& name);

namespace kernels {
// The factories, one per kernels.def line (defined in kernels/<name>.cpp).
#define SAFEPATH_GP_KERNEL(id, description) std::unique_ptr<Kernel> make_##id();
#include "gp/kernels.def"
#undef SAFEPATH_GP_KERNEL
}  // namespace kernels

}  // namespace safepath::gp

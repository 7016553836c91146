#include "gp/registry.hpp"

#include "io/error.hpp"

namespace safepath::gp {
namespace {

struct Entry {
  const char* name;
  const char* description;
  std::unique_ptr<Kernel> (*make)();
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> list = {
#define SAFEPATH_GP_KERNEL(id, description) {#id, description, &kernels::make_##id},
#include "gp/kernels.def"
#undef SAFEPATH_GP_KERNEL
  };
  return list;
}

const Entry& find(const std::string& name) {
  for (const auto& e : entries())
    if (name == e.name) return e;
  std::string known;
  for (const auto& e : entries()) known += (known.empty() ? "" : ", ") + std::string(e.name);
  throw io::InputError("kernel '" + name + "'", "name", "one of the known kernels: " + known);
}

}  // namespace

std::unique_ptr<Kernel> make_kernel(const std::string& name) { return find(name).make(); }

std::vector<std::string> kernel_names() {
  std::vector<std::string> names;
  for (const auto& e : entries()) names.emplace_back(e.name);
  return names;
}

std::string kernel_description(const std::string& name) { return find(name).description; }

}  // namespace safepath::gp

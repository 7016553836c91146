#include "safepath/gp/registry.hpp"

#include <mutex>
#include <stdexcept>

#include "safepath/io/error.hpp"

namespace safepath::gp {
namespace {

struct Entry {
  std::string name;
  std::string description;
  KernelFactory make;
};

// The kernels.def list, then whatever register_kernel added. Registration
// normally happens during static initialisation, but a program may add a
// kernel later while study threads look kernels up, hence the lock.
struct Registry {
  std::mutex mutex;
  std::vector<Entry> entries = {
#define SAFEPATH_GP_KERNEL(id, description) {#id, description, &kernels::make_##id},
#include "safepath/gp/kernels.def"
#undef SAFEPATH_GP_KERNEL
  };
};

Registry& registry() {
  static Registry r;
  return r;
}

std::string known_names(const std::vector<Entry>& entries) {
  std::string known;
  for (const auto& e : entries) known += (known.empty() ? "" : ", ") + e.name;
  return known;
}

const Entry& find(const std::vector<Entry>& entries, const std::string& name) {
  for (const auto& e : entries)
    if (name == e.name) return e;
  throw io::InputError("kernel '" + name + "'", "name", "one of the known kernels: " + known_names(entries));
}

}  // namespace

std::unique_ptr<Kernel> make_kernel(const std::string& name) {
  KernelFactory make;
  {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    make = find(r.entries, name).make;
  }
  return make();
}

std::vector<std::string> kernel_names() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& e : r.entries) names.push_back(e.name);
  return names;
}

std::string kernel_description(const std::string& name) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return find(r.entries, name).description;
}

bool register_kernel(const std::string& name, const std::string& description, KernelFactory make) {
  bool identifier = !name.empty();
  for (const char c : name) identifier = identifier && ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_');
  if (!identifier) throw std::invalid_argument("register_kernel: '" + name + "' is not a name of [a-z0-9_]");
  if (!make) throw std::invalid_argument("register_kernel: '" + name + "' has no factory");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& e : r.entries)
    if (e.name == name) throw std::invalid_argument("register_kernel: the name '" + name + "' is taken");
  r.entries.push_back({name, description, std::move(make)});
  return true;
}

}  // namespace safepath::gp

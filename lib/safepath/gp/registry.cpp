#include "safepath/gp/registry.hpp"

#include <algorithm>
#include <mutex>
#include <stdexcept>

#include "safepath/gp/composite.hpp"
#include "safepath/core/error.hpp"

namespace safepath::gp {
namespace {

struct Entry {
  std::string name;
  std::string description;
  KernelFactory make;
  KernelFactory make_unit;  // empty: no unit-variance form
  KernelTraits traits;
};

Entry leaf_entry(std::string name, std::string description, KernelFactory make_unit, KernelTraits traits) {
  KernelFactory make = [make_unit] { return scaled(make_unit()); };
  return {std::move(name), std::move(description), std::move(make), std::move(make_unit), std::move(traits)};
}

// The kernels.def list, then whatever register_kernel added. Registration
// normally happens during static initialisation, but a program may add a
// kernel later while study threads look kernels up, hence the lock.
struct Registry {
  std::mutex mutex;
  std::vector<Entry> entries = {
#define SAFEPATH_GP_LEAF(id, label, local_k, description) \
  leaf_entry(#id, description, &kernels::make_unit_##id, KernelTraits{label, local_k}),
#define SAFEPATH_GP_KERNEL(id, label, local_k, description) \
  Entry{#id, description, &kernels::make_##id, nullptr, KernelTraits{label, local_k}},
#include "safepath/gp/kernels.def"
#undef SAFEPATH_GP_LEAF
#undef SAFEPATH_GP_KERNEL
  };
};

Registry& registry() {
  static Registry r;
  return r;
}

// A copy, so that factories run (and may look kernels up) without the lock.
std::vector<Entry> entries() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  return r.entries;
}

std::string known_names(const std::vector<Entry>& entries) {
  std::string known;
  for (const auto& e : entries) known += (known.empty() ? "" : ", ") + e.name;
  return known;
}

const Entry* find(const std::vector<Entry>& entries, const std::string& name) {
  for (const auto& e : entries)
    if (name == e.name) return &e;
  return nullptr;
}

// The combinations and how many kernels each takes.
int arity(const std::string& name) {
  if (name == "scale") return 1;
  if (name == "sum" || name == "prod") return 2;
  return 0;
}

bool name_char(char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; }

// The spec's syntax: a name, or a combination with its arguments; pos is the
// name's 0-based character position, for errors.
struct Node {
  std::string name;
  std::vector<Node> args;
  std::size_t pos = 0;
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& where) : text_(text), where_(where) {}

  Node parse() {
    const bool prefix_form = text_.find('-') != std::string::npos && text_.find_first_of("(),") == std::string::npos;
    Node n = prefix_form ? parse_prefix() : parse_call();
    skip_spaces();
    if (prefix_form ? token_ < tokens_.size() : at_ < text_.size())
      fail(prefix_form ? tokens_[token_].second : at_, "the end of the kernel after '" + text_of(n) + "'");
    return n;
  }

  [[noreturn]] void fail(std::size_t at, const std::string& expected) const {
    std::string found = "the end";
    if (at < text_.size()) {
      std::size_t end = at;
      while (end < text_.size() && name_char(text_[end])) ++end;
      found = "'" + text_.substr(at, std::max<std::size_t>(end - at, 1)) + "'";
    }
    if (found == "'" + text_ + "'") throw core::InputError(where_, found, expected);  // a bare name: no position needed
    throw core::InputError(where_, "'" + text_ + "' at character " + std::to_string(at + 1) + " (" + found + ")",
                         expected);
  }

 private:
  void skip_spaces() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t')) ++at_;
  }

  static std::string text_of(const Node& n) {
    if (n.args.empty()) return n.name;
    std::string s = n.name + "(";
    for (std::size_t i = 0; i < n.args.size(); ++i) s += (i ? "," : "") + text_of(n.args[i]);
    return s + ")";
  }

  // name | name '(' spec (',' spec)* ')'
  Node parse_call() {
    skip_spaces();
    Node n;
    n.pos = at_;
    while (at_ < text_.size() && name_char(text_[at_])) n.name += text_[at_++];
    if (n.name.empty())
      fail(at_, "a kernel name ([a-z0-9_]+) or expression");
    skip_spaces();
    const int want = arity(n.name);
    if (want == 0) {
      if (at_ < text_.size() && text_[at_] == '(')
        fail(n.pos, "sum, prod or scale before '(' ('" + n.name + "' is a kernel, not a combination)");
      return n;
    }
    if (at_ >= text_.size() || text_[at_] != '(') fail(at_, "'(' after '" + n.name + "'");
    ++at_;
    for (int a = 0; a < want; ++a) {
      if (a > 0) {
        skip_spaces();
        if (at_ >= text_.size() || text_[at_] != ',')
          fail(at_, "',' and the second kernel of '" + n.name + "(' at character " + std::to_string(n.pos + 1) +
                        " (" + n.name + " takes " + std::to_string(want) + ")");
        ++at_;
      }
      n.args.push_back(parse_call());
    }
    skip_spaces();
    if (at_ >= text_.size() || text_[at_] != ')')
      fail(at_, "')' closing '" + n.name + "(' at character " + std::to_string(n.pos + 1) + " (" + n.name + " takes " +
                    std::to_string(want) + (want == 1 ? " kernel)" : " kernels)"));
    ++at_;
    return n;
  }

  // The file-safe form: names joined by '-', combinations first.
  Node parse_prefix() {
    if (tokens_.empty()) {
      std::size_t start = 0;
      for (std::size_t i = 0; i <= text_.size(); ++i)
        if (i == text_.size() || text_[i] == '-') {
          tokens_.emplace_back(text_.substr(start, i - start), start);
          start = i + 1;
        }
    }
    if (token_ >= tokens_.size()) fail(text_.size(), "another kernel name");
    const auto& [word, pos] = tokens_[token_++];
    for (const char c : word)
      if (!name_char(c)) fail(pos, "a kernel name ([a-z0-9_]) between the '-'");
    if (word.empty()) fail(pos, "a kernel name between the '-'");
    Node n;
    n.name = word;
    n.pos = pos;
    for (int a = 0; a < arity(word); ++a) n.args.push_back(parse_prefix());
    return n;
  }

  const std::string& text_;
  const std::string& where_;
  std::size_t at_ = 0;
  std::vector<std::pair<std::string, std::size_t>> tokens_;
  std::size_t token_ = 0;
};

struct Built {
  std::unique_ptr<Kernel> kernel;
  KernelInfo info;
  bool is_sum = false;  // for the label's parentheses
};

Built build(const Node& n, bool top, const std::vector<Entry>& known, const Parser& parser) {
  Built b;
  if (arity(n.name) == 0) {
    const Entry* e = find(known, n.name);
    if (!e)
      parser.fail(n.pos, "one of the known kernels: " + known_names(known) +
                             (top ? ", or an expression of them: sum(a,b), prod(a,b), scale(a)" : ""));
    b.kernel = !top && e->make_unit ? e->make_unit() : e->make();
    b.info = {e->name, e->name, e->traits.label.empty() ? e->name : e->traits.label, e->traits.local_neighbours,
              e->description};
    return b;
  }
  std::vector<Built> parts;
  for (const auto& a : n.args) parts.push_back(build(a, false, known, parser));
  KernelInfo& info = b.info;
  info.name = n.name;
  info.expression = n.name + "(";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    info.name += "-" + parts[i].info.name;
    info.expression += (i ? "," : "") + parts[i].info.expression;
    info.local_neighbours = std::max(info.local_neighbours, parts[i].info.local_neighbours);
  }
  info.expression += ")";
  info.description = info.expression;
  if (n.name == "scale") {
    for (const auto& h : parts[0].kernel->hyper_names())
      if (h == "log_sf")
        parser.fail(n.args[0].pos, "a kernel without a signal variance of its own inside scale(...) ('" +
                                       parts[0].info.expression + "' has log_sf)");
    b.kernel = std::make_unique<Scaled>(std::move(parts[0].kernel), 0.0, info.expression);
    info.label = parts[0].info.label;  // sf^2 does not change what the kernel is
    b.is_sum = parts[0].is_sum;
  } else if (n.name == "sum") {
    b.kernel = std::make_unique<Sum>(std::move(parts[0].kernel), std::move(parts[1].kernel), info.expression,
                                     std::array<std::string, 2>{"k1", "k2"});
    info.label = parts[0].info.label + " + " + parts[1].info.label;
    b.is_sum = true;
  } else {
    const auto factor = [](const Built& p) { return p.is_sum ? "(" + p.info.label + ")" : p.info.label; };
    info.label = factor(parts[0]) + " × " + factor(parts[1]);
    b.kernel = std::make_unique<Product>(std::move(parts[0].kernel), std::move(parts[1].kernel), info.expression,
                                         std::array<std::string, 2>{"k1", "k2"});
  }
  return b;
}

Built build_spec(const std::string& spec, const std::string& where) {
  Parser parser(spec, where);
  const Node tree = parser.parse();
  return build(tree, true, entries(), parser);
}

void check_name(const std::string& name, const KernelFactory& make, const KernelTraits& traits) {
  if (traits.label.find_first_of(",\n") != std::string::npos)
    throw std::invalid_argument("register_kernel: the label of '" + name + "' has a comma or a line break (CSV cells)");
  if (traits.local_neighbours < 0)
    throw std::invalid_argument("register_kernel: the local_neighbours of '" + name + "' is negative");
  bool identifier = !name.empty();
  for (const char c : name) identifier = identifier && name_char(c);
  if (!identifier) throw std::invalid_argument("register_kernel: '" + name + "' is not a name of [a-z0-9_]");
  if (arity(name) > 0) throw std::invalid_argument("register_kernel: '" + name + "' is reserved for expressions");
  if (!make) throw std::invalid_argument("register_kernel: '" + name + "' has no factory");
}

bool add(Entry entry) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (find(r.entries, entry.name))
    throw std::invalid_argument("register_kernel: the name '" + entry.name + "' is taken");
  r.entries.push_back(std::move(entry));
  return true;
}

}  // namespace

std::unique_ptr<Kernel> make_kernel(const std::string& spec, const std::string& where) {
  return build_spec(spec, where).kernel;
}

KernelInfo kernel_info(const std::string& spec, const std::string& where) { return build_spec(spec, where).info; }

std::unique_ptr<Kernel> make_leaf(const std::string& name) {
  const auto known = entries();
  const Entry* e = find(known, name);
  if (!e || !e->make_unit) {
    std::string leaves;
    for (const auto& k : known)
      if (k.make_unit) leaves += (leaves.empty() ? "" : ", ") + k.name;
    throw core::InputError("kernel leaf '" + name + "'", "name", "one of the unit-variance leaves: " + leaves);
  }
  return e->make_unit();
}

std::vector<std::string> kernel_names() {
  std::vector<std::string> names;
  for (const auto& e : entries()) names.push_back(e.name);
  return names;
}

std::string kernel_description(const std::string& name) {
  const auto known = entries();
  const Entry* e = find(known, name);
  if (!e) throw core::InputError("kernel '" + name + "'", "name", "one of the known kernels: " + known_names(known));
  return e->description;
}

std::vector<std::string> split_kernel_list(const std::string& text, const std::string& flag) {
  std::vector<std::string> items;
  if (text.find_first_not_of(" \t") == std::string::npos) return items;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ',';
    if (c == '(') ++depth;
    if (c == ')' && depth-- == 0)
      throw core::InputError(flag, "'" + text + "' at character " + std::to_string(i + 1) + " (')')",
                           "a '(' before it");
    if (c != ',' || (depth > 0 && i < text.size())) continue;
    std::string item = text.substr(start, i - start);
    const auto first = item.find_first_not_of(" \t"), last = item.find_last_not_of(" \t");
    if (first == std::string::npos)
      throw core::InputError(flag, "kernel " + std::to_string(items.size() + 1) + " of '" + text + "'",
                           "a kernel name or expression, found nothing");
    items.push_back(item.substr(first, last - first + 1));
    start = i + 1;
  }
  return items;
}

std::vector<KernelInfo> parse_kernel_list(const std::string& text, const std::string& flag) {
  std::vector<KernelInfo> infos;
  for (const auto& item : split_kernel_list(text, flag)) infos.push_back(kernel_info(item, flag));
  return infos;
}

std::vector<KernelInfo> registered_kernels() {
  std::vector<KernelInfo> infos;
  for (const auto& name : kernel_names()) infos.push_back(kernel_info(name));
  return infos;
}

std::string kernels_csv(const std::vector<KernelInfo>& kernels) {
  std::string out = "name,label,local_k,stationary,structure,hyperparameters\n";
  for (const auto& info : kernels) {
    const auto k = make_kernel(info.name);
    std::string names;
    for (const auto& h : k->hyper_names()) names += (names.empty() ? "" : ";") + h;
    std::string structure = info.name;  // a kernel built of parts the registry does not know: itself
    try {
      structure = kernel_info(k->expression()).name;
    } catch (const core::InputError&) {
    }
    out += info.name + "," + info.label + "," + std::to_string(info.local_neighbours) + "," +
           (k->stationary() ? "1" : "0") + "," + structure + "," + names + "\n";
  }
  return out;
}

bool register_kernel(const std::string& name, const std::string& description, KernelFactory make,
                     KernelTraits traits) {
  check_name(name, make, traits);
  return add({name, description, std::move(make), nullptr, std::move(traits)});
}

bool register_leaf(const std::string& name, const std::string& description, KernelFactory make_unit,
                   KernelTraits traits) {
  check_name(name, make_unit, traits);
  return add(leaf_entry(name, description, std::move(make_unit), std::move(traits)));
}

}  // namespace safepath::gp

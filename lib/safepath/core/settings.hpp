#pragma once
// Settings described once. Every option struct that decides a number lists
// its fields in one free function, found by argument-dependent lookup:
//
//   template <class V, class S> core::if_settings<S, SurveyConfig> describe(V& v, S& c) {
//     v.setting("lane_spacing_m", c.lane_spacing_m, "distance between adjacent lawnmower legs, m");
//     v.unit("seed", c.seed, "sensor noise");
//   }
//
// S is the struct, const or not, so one list serves the visitors that read
// (the unit key, the manifest) and the tests' one that changes a field. Each
// field is one of three kinds:
//   setting: decides the numbers of every unit; it is in the unit key.
//   unit:    names the units (scenarios, seeds, kernels, α): each unit's own
//            name carries it, so the key leaves it out.
//   place:   where and how the run goes (folders, jobs, threads, shards);
//            never moves a number.
// v.group(name, member) describes a nested option struct by its own list.
// tests/unit/study/unit_keys_test.cpp holds every list to its struct's
// field count and every setting to a change of the key.
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "safepath/core/text.hpp"

namespace safepath::core {

// The return type of a describe() overload for struct T, const or not.
template <class S, class T>
using if_settings = std::enable_if_t<std::is_same_v<std::remove_const_t<S>, T>>;

class SettingsKey;

// Whether T has a describe() list.
template <class T, class = void>
struct has_describe : std::false_type {};
template <class T>
struct has_describe<T, std::void_t<decltype(describe(std::declval<SettingsKey&>(), std::declval<const T&>()))>>
    : std::true_type {};

template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

template <class S>
std::string settings_key_of(const S& options);

// A value as the key and the manifest spell it: numbers by core::format_number
// (shortest round trip), lists joined by ':', enums by their to_string, an
// empty optional as "default", a described struct as "(its key)".
template <class T>
std::string setting_text(const T& value) {
  if constexpr (is_optional<T>::value) {
    return value ? setting_text(*value) : "default";
  } else if constexpr (has_describe<T>::value) {
    return "(" + settings_key_of(value) + ")";
  } else if constexpr (std::is_same_v<T, bool>) {
    return value ? "true" : "false";
  } else if constexpr (std::is_enum_v<T>) {
    using std::to_string;
    return std::string(to_string(value));
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else if constexpr (std::is_floating_point_v<T>) {
    return format_number(static_cast<double>(value));
  } else if constexpr (std::is_convertible_v<T, std::string>) {
    return std::string(value);
  } else {
    std::string s;
    for (const auto& x : value) s += (s.empty() ? "" : ":") + setting_text(x);
    return s;
  }
}

// The unit key's part for one option struct: " name=value" for each setting,
// nested groups as "group.name". Unit and place fields are left out.
class SettingsKey {
 public:
  explicit SettingsKey(std::string prefix = "") : prefix_(std::move(prefix)) {}
  template <class T>
  void setting(const char* name, const T& value, const char* /*doc*/) {
    text_ += " " + prefix_ + name + "=" + setting_text(value);
  }
  template <class T>
  void unit(const char*, const T&, const char*) {}
  template <class T>
  void place(const char*, const T&, const char*) {}
  template <class S>
  void group(const char* name, const S& sub) {
    SettingsKey inner(prefix_ + name + ".");
    describe(inner, sub);
    text_ += inner.text_;
  }
  const std::string& str() const { return text_; }

 private:
  std::string prefix_, text_;
};

// The settings of `options` as the unit key spells them, without the leading space.
template <class S>
std::string settings_key_of(const S& options) {
  SettingsKey k;
  describe(k, options);
  return k.str().empty() ? std::string() : k.str().substr(1);
}

// The number of fields a describe() lists at its own level (a group counts
// once), for the test that holds each list to its struct.
class FieldCounter {
 public:
  template <class T>
  void setting(const char*, const T&, const char*) { ++n; }
  template <class T>
  void unit(const char*, const T&, const char*) { ++n; }
  template <class T>
  void place(const char*, const T&, const char*) { ++n; }
  template <class S>
  void group(const char*, const S&) { ++n; }
  std::size_t n = 0;
};

}  // namespace safepath::core

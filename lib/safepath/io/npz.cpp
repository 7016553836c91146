#include "safepath/io/npz.hpp"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/error.hpp"
#include "safepath/io/zip_archive.hpp"

namespace safepath::io {
namespace {

// The dtypes read, by their descr. '|' marks single bytes (no byte order);
// '>' (big-endian) is refused by not being listed.
struct Dtype {
  int bytes;
  char kind;  // 'i' signed, 'u' unsigned, 'f' float
};
const std::map<std::string, Dtype>& dtypes() {
  static const std::map<std::string, Dtype> table = {
      {"|i1", {1, 'i'}}, {"|u1", {1, 'u'}}, {"<i2", {2, 'i'}}, {"<u2", {2, 'u'}}, {"<i4", {4, 'i'}},
      {"<u4", {4, 'u'}}, {"<i8", {8, 'i'}}, {"<u8", {8, 'u'}}, {"<f4", {4, 'f'}}, {"<f8", {8, 'f'}}};
  return table;
}

// A value of the header's Python literal: only what NEP 1 headers hold.
struct Literal {
  enum class Kind { text, boolean, tuple } kind = Kind::text;
  std::string text;
  bool boolean = false;
  std::vector<std::size_t> tuple;
};

// Parses "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }".
class HeaderParser {
 public:
  HeaderParser(const std::string& text, const std::string& where, const std::string& field)
      : s_(text), where_(where), field_(field + " .npy header") {}

  std::map<std::string, Literal> dict() {
    std::map<std::string, Literal> out;
    expect('{');
    while (peek() != '}') {
      const std::string key = quoted();
      expect(':');
      out[key] = value(key);
      if (peek() == ',') ++at_;
      else if (peek() != '}') fail("',' or '}' after the value of '" + key + "'");
    }
    ++at_;
    return out;
  }

 private:
  [[noreturn]] void fail(const std::string& expected) const {
    throw core::InputError(where_, field_, expected + " at character " + std::to_string(at_ + 1) + " of \"" + s_ + "\"");
  }
  char peek() {
    while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_]))) ++at_;
    return at_ < s_.size() ? s_[at_] : '\0';
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("'") + c + "'");
    ++at_;
  }
  std::string quoted() {
    const char q = peek();
    if (q != '\'' && q != '"') fail("a quoted name");
    const std::size_t end = s_.find(q, at_ + 1);
    if (end == std::string::npos) fail("a closing quote");
    std::string t = s_.substr(at_ + 1, end - at_ - 1);
    at_ = end + 1;
    return t;
  }
  std::size_t whole_number() {
    if (!std::isdigit(static_cast<unsigned char>(peek()))) fail("a whole number in the shape");
    std::size_t v = 0;
    for (; at_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[at_])); ++at_) {
      const std::size_t digit = s_[at_] - '0';
      if (v > (std::numeric_limits<std::size_t>::max() - digit) / 10) fail("a dimension that fits in 64 bits");
      v = v * 10 + digit;
    }
    return v;
  }
  Literal value(const std::string& key) {
    Literal v;
    const char c = peek();
    if (c == '\'' || c == '"') {
      v.text = quoted();
    } else if (s_.compare(at_, 4, "True") == 0 || s_.compare(at_, 5, "False") == 0) {
      v.kind = Literal::Kind::boolean;
      v.boolean = s_[at_] == 'T';
      at_ += v.boolean ? 4 : 5;
    } else if (c == '(') {
      v.kind = Literal::Kind::tuple;
      ++at_;
      while (peek() != ')') {
        v.tuple.push_back(whole_number());
        if (peek() == ',') ++at_;
        else if (peek() != ')') fail("',' or ')' in the shape");
      }
      ++at_;
    } else if (key == "descr" && c == '[') {
      fail("a simple dtype such as '<f4' (structured dtypes are not read)");
    } else {
      fail("a string, True, False or a tuple as the value of '" + key + "'");
    }
    return v;
  }

  const std::string& s_;
  const std::string& where_;
  std::string field_;
  std::size_t at_ = 0;
};

std::uint64_t little_endian(const char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
  return v;
}

double decode(const char* p, const Dtype& t) {
  const std::uint64_t bits = little_endian(p, t.bytes);
  if (t.kind == 'f') {
    if (t.bytes == 4) {
      float f;
      const auto b = static_cast<std::uint32_t>(bits);
      std::memcpy(&f, &b, 4);
      return f;
    }
    double d;
    std::memcpy(&d, &bits, 8);
    return d;
  }
  if (t.kind == 'u') return static_cast<double>(bits);
  // Sign-extend a two's-complement integer of t.bytes bytes.
  const int shift = 64 - 8 * t.bytes;
  return static_cast<double>(static_cast<std::int64_t>(bits << shift) >> shift);
}

}  // namespace

NpyArray parse_npy(const std::string& bytes, const std::string& where, const std::string& field) {
  static const std::string magic = "\x93NUMPY";
  if (bytes.size() < 10 || bytes.compare(0, magic.size(), magic) != 0)
    throw core::InputError(where, field, "a .npy file starting with \\x93NUMPY");
  const int major = static_cast<unsigned char>(bytes[6]);
  if (major < 1 || major > 3)
    throw core::InputError(where, field, ".npy format version 1, 2 or 3, found " + std::to_string(major));
  const int length_bytes = major == 1 ? 2 : 4;
  if (bytes.size() < 8u + length_bytes) throw core::InputError(where, field, "a complete .npy header (truncated)");
  const std::uint64_t header_length = little_endian(bytes.data() + 8, length_bytes);
  const std::uint64_t data = 8 + length_bytes + header_length;
  if (data > bytes.size()) throw core::InputError(where, field, "a complete .npy header (truncated)");
  const std::string header = bytes.substr(8 + length_bytes, header_length);
  auto dict = HeaderParser(header, where, field).dict();

  for (const char* key : {"descr", "fortran_order", "shape"})
    if (!dict.count(key)) throw core::InputError(where, field + " .npy header", std::string("a '") + key + "' entry");
  const Literal& descr = dict["descr"];
  const Literal& fortran = dict["fortran_order"];
  const Literal& shape = dict["shape"];
  if (descr.kind != Literal::Kind::text) throw core::InputError(where, field + " descr", "a dtype string such as '<f4'");
  if (fortran.kind != Literal::Kind::boolean) throw core::InputError(where, field + " fortran_order", "True or False");
  if (shape.kind != Literal::Kind::tuple) throw core::InputError(where, field + " shape", "a tuple of whole numbers");
  const auto type = dtypes().find(descr.text);
  if (type == dtypes().end())
    throw core::InputError(where, field + " descr",
                     "a little-endian integer or float dtype (|i1 |u1 <i2 <u2 <i4 <u4 <i8 <u8 <f4 <f8), found '" +
                         descr.text + "'");
  // Fortran order is refused rather than transposed: the grids read here are
  // written by np.savez from C-ordered arrays, and a silent transpose would
  // turn a field on its side.
  if (fortran.boolean)
    throw core::InputError(where, field + " fortran_order", "False (C order); this array is stored in Fortran order");

  NpyArray out;
  out.descr = descr.text;
  out.shape = shape.tuple;
  std::size_t count = 1;
  for (std::size_t d : out.shape) {
    if (d != 0 && count > std::numeric_limits<std::size_t>::max() / d / 8)
      throw core::InputError(where, field + " shape", "a shape whose size fits in memory");
    count *= d;
  }
  const std::size_t expected = count * type->second.bytes;
  if (bytes.size() - data != expected)
    throw core::InputError(where, field, std::to_string(expected) + " bytes of data after the header (shape × " +
                                       std::to_string(type->second.bytes) + " bytes), found " +
                                       std::to_string(bytes.size() - data));
  out.values.resize(count);
  for (std::size_t k = 0; k < count; ++k) out.values[k] = decode(bytes.data() + data + k * type->second.bytes, type->second);
  return out;
}

NpyArray parse_npz_array(const std::string& bytes, const std::string& where, const std::string& name) {
  const ZipArchive zip(bytes, where);
  const std::string entry = name + ".npy";
  if (!zip.contains(entry)) {
    std::string arrays;
    for (std::string n : zip.names()) {
      if (n.size() > 4 && n.compare(n.size() - 4, 4, ".npy") == 0) n.resize(n.size() - 4);
      arrays += (arrays.empty() ? "" : ", ") + n;
    }
    throw core::InputError(where, "array '" + name + "'",
                     "an array of the .npz (it holds: " + (arrays.empty() ? std::string("nothing") : arrays) + ")");
  }
  return parse_npy(zip.extract(entry), where, "array '" + name + "'");
}

NpyArray read_npz_array(const std::string& path, const std::string& name) {
  return parse_npz_array(core::read_file(path), path, name);
}

}  // namespace safepath::io

#pragma once
// One array out of a NumPy .npz archive (a zip of .npy files, lib/safepath/io/zip_archive.hpp),
// converted to double. The .npy format (NumPy Enhancement Proposal 1, versions
// 1.0, 2.0 and 3.0) is a magic string, a version, a Python-literal header
// {'descr': ..., 'fortran_order': ..., 'shape': (...)} and the raw values.
// Read: little-endian integers of 1, 2, 4 and 8 bytes (signed and unsigned)
// and floats of 4 and 8 bytes, C order only. Everything else, and every
// malformed file, is an core::InputError naming the file, the array and what was
// expected, on one line.
#include <cstddef>
#include <string>
#include <vector>

namespace safepath::io {

struct NpyArray {
  std::string descr;               // as the header gives it, e.g. "<f4"
  std::vector<std::size_t> shape;  // () for a scalar
  std::vector<double> values;      // C (row-major) order, one per element
  std::size_t size() const { return values.size(); }
};

// Array `name` (without ".npy") of the .npz at `path`.
NpyArray read_npz_array(const std::string& path, const std::string& name);

// The same from the archive's bytes; `where` names it in errors.
NpyArray parse_npz_array(const std::string& bytes, const std::string& where, const std::string& name);

// One .npy file's bytes; errors name `where` and `field` (e.g. "array 'topo'").
NpyArray parse_npy(const std::string& bytes, const std::string& where, const std::string& field);

}  // namespace safepath::io

// Fuzzes the .npz reader (zip directory, stored and deflated entries, .npy
// headers): any bytes either give arrays whose value count is the product of
// their shape, or raise core::InputError; anything else (another exception, a
// crash, an allocation blown up by a header) is a bug.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "safepath/core/error.hpp"
#include "safepath/io/npz.hpp"
#include "safepath/io/zip_archive.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safepath;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const io::ZipArchive zip(bytes, "fuzz.npz");
    for (const std::string& name : zip.names()) {
      try {
        const io::NpyArray a = io::parse_npy(zip.extract(name), "fuzz.npz", name);
        std::size_t count = 1;
        for (std::size_t d : a.shape) count *= d;
        if (a.values.size() != count) std::abort();
      } catch (const core::InputError&) {
      }
    }
  } catch (const core::InputError&) {
  }
  return 0;
}

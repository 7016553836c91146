"""Writes the .npz fixtures of tests/unit/io/npz_test.cpp and the bad-input catalogue.

Run once with Debian's NumPy: /usr/bin/python3 tests/data/npz/make_fixtures.py
(from the repository root). The values are what the tests expect back.
"""
import io
import os
import zipfile

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
arrays = {
    "f4": np.array([[1.5, -2.25, 3.0], [4.0, 5.5, -6.125]], dtype="<f4"),
    "f8": np.array([0.1, -1e300, 2.5], dtype="<f8"),
    "i2": np.array([[-32768, 32767], [0, -1]], dtype="<i2"),
    "i4": np.array([2147483647, -2147483648, 7], dtype="<i4"),
    "u1": np.array([0, 255], dtype="|u1"),
    "step": np.float64(1 / 1200),
}
# np.savez stores its entries (zip method 0), np.savez_compressed deflates them (8).
np.savez(os.path.join(here, "stored.npz"), **arrays)
np.savez_compressed(os.path.join(here, "deflate.npz"), **arrays)

# .npy format versions 2.0 and 3.0 (4-byte header length), stored.
with zipfile.ZipFile(os.path.join(here, "versions.npz"), "w", zipfile.ZIP_STORED) as z:
    for version in [(2, 0), (3, 0)]:
        b = io.BytesIO()
        np.lib.format.write_array(b, arrays["f4"], version=version)
        z.writestr("v%d.npy" % version[0], b.getvalue())

# What the reader refuses: Fortran order, a complex and a big-endian dtype.
np.savez(os.path.join(here, "fortran.npz"), a=np.asfortranarray(np.arange(6.0).reshape(2, 3)))
np.savez(os.path.join(here, "unsupported.npz"), complex=np.zeros(2, dtype="<c16"),
         big_endian=np.zeros(2, dtype=">f8"))

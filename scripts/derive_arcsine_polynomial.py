#!/usr/bin/env python3
"""Derives the polynomial behind lib/safepath/gp/kernels/arcsine.hpp.

asin(x) = x + x s P(s) with s = x^2. arcsine() only needs |x| <= sin(pi/8)
(0 <= s <= sin^2(pi/8) = 0.146), where P is smooth, P(0) = 1/6, and a
near-minimax (Chebyshev) fit of degree 9 has an absolute error of about
1.4e-16, which moves asin(x) by at most s * 1.4e-16 <= 2.1e-17, under a fifth
of an ulp. The fit is computed here at 50 significant digits (Debian's
python3-mpmath) and printed as C++ literals, highest degree first (the order
Horner's rule uses).

Usage: scripts/derive_arcsine_polynomial.py [--degree D]
"""
import argparse
import sys

try:
    import mpmath as mp
except ImportError:  # pragma: no cover - a clear message instead of a trace
    sys.exit("derive_arcsine_polynomial.py: needs mpmath (apt-get install python3-mpmath)")


def p_of_s(s):
    """(asin(x) - x) / (x s) with x = sqrt(s); its limit 1/6 at s = 0."""
    if s == 0:
        return mp.mpf(1) / 6
    x = mp.sqrt(s)
    return (mp.asin(x) - x) / (x * s)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--degree", type=int, default=9, help="degree of P in s (default 9)")
    args = parser.parse_args()
    mp.mp.dps = 50
    top = mp.sin(mp.pi / 8) ** 2
    coefficients, error = mp.chebyfit(p_of_s, [0, top], args.degree + 1, error=True)
    print(f"// degree {args.degree} in s on [0, sin^2(pi/8)], max |error| {mp.nstr(error, 3)} (mpmath chebyfit)")
    for c in coefficients:  # highest degree first
        print(f"    {mp.nstr(c, 17, min_fixed=1, max_fixed=0)},")


if __name__ == "__main__":
    main()

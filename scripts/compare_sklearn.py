#!/usr/bin/env python3
"""Times one NLML + gradient evaluation of the additive Matern GP in safepath
(bench/gp_fit --time-repeats) against scikit-learn's
GaussianProcessRegressor.log_marginal_likelihood(theta, eval_gradient=True)
for the same kernel, data and hyperparameters, in the same run on the same
machine, and checks that both give the same numbers.

The data are generated here deterministically (NumPy PCG64, --seed) and handed
to gp_fit as a CSV, so both sides see identical doubles. Run with the system
Python that has python3-sklearn:

    /usr/bin/python3 scripts/compare_sklearn.py --binary build/bench/gp_fit --n 2000
"""
import argparse
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import ConstantKernel as C, Matern, WhiteKernel


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--binary", default="build/bench/gp_fit", help="path to gp_fit (default: %(default)s)")
    ap.add_argument("--n", type=int, default=2000, help="number of observations (default: %(default)s)")
    ap.add_argument("--seed", type=int, default=1, help="data seed (default: %(default)s)")
    ap.add_argument("--repeats", type=int, default=3, help="timed repeats per side, fastest kept (default: %(default)s)")
    ap.add_argument("--threads", type=int, default=0, help="gp_fit --threads (0 = all cores; default: %(default)s)")
    args = ap.parse_args()

    # Field like the oracle's set A: a step in x plus a wave in y, 256 m square.
    rng = np.random.default_rng(args.seed)
    X = rng.uniform(0.0, 256.0, size=(args.n, 2))
    y = 0.6 * (X[:, 0] > 128.0) + 0.2 * (1.0 + np.sin(X[:, 1] / 15.0)) + rng.normal(0.0, 0.05, size=args.n)
    ell3, sf3, ell5, sf5, sn = 10.0, 0.4, 20.0, 0.3, 0.1
    log_hyp = [math.log(ell3), math.log(sf3), math.log(ell5), math.log(sf5), math.log(sn)]

    with tempfile.TemporaryDirectory() as tmp:
        train = os.path.join(tmp, "train.csv")
        np.savetxt(train, np.column_stack([X, y]), delimiter=",", fmt="%.17g", header="x,y,value", comments="")
        cmd = [args.binary, "--train", train, "--kernel", "matern_add",
               "--hyp", ",".join("%.17g" % h for h in log_hyp), "--out", os.path.join(tmp, "out"),
               "--time-repeats", str(args.repeats), "--threads", str(args.threads)]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        fit = {}
        with open(os.path.join(tmp, "out", "fit.csv")) as f:
            next(f)
            for line in f:
                k, v = line.rstrip("\n").split(",", 1)
                fit[k] = v
    ours_s = float(fit["nlml_grad_seconds"])
    ours_nlml = float(fit["nlml"])
    names = ["matern3.log_ell", "matern3.log_sf", "matern5.log_ell", "matern5.log_sf", "log_sn"]
    ours_grad = np.array([float(fit["dnlml_" + k]) for k in names])

    # The reference's own cross-check kernel (oracle README): all five free, so
    # eval_gradient covers them all.
    kernel = (C(sf3 ** 2) * Matern(ell3, nu=1.5) + C(sf5 ** 2) * Matern(ell5, nu=2.5) + WhiteKernel(sn ** 2))
    gpr = GaussianProcessRegressor(kernel=kernel, alpha=0.0, optimizer=None).fit(X, y)
    theta = gpr.kernel_.theta  # [log sf3^2, log ell3, log sf5^2, log ell5, log sn^2]
    best = math.inf
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        lml, grad = gpr.log_marginal_likelihood(theta, eval_gradient=True)
        best = min(best, time.perf_counter() - t0)
    # To GPML's parameters: d/dlog s = 2 d/dlog s^2; NLML = -LML.
    sk_grad = -np.array([grad[1], 2 * grad[0], grad[3], 2 * grad[2], 2 * grad[4]])
    rel_nlml = abs(ours_nlml + lml) / abs(lml)
    rel_grad = np.max(np.abs(ours_grad - sk_grad) / np.maximum(np.abs(sk_grad), 1e-12))

    print("n = %d, kernel matern_add, hyperparameters ell3=%g sf3=%g ell5=%g sf5=%g sn=%g"
          % (args.n, ell3, sf3, ell5, sf5, sn))
    print("safepath  NLML + gradient: %.4f s  (gp_fit --threads %d, fastest of %d)" % (ours_s, args.threads, args.repeats))
    print("sklearn   NLML + gradient: %.4f s  (scikit-learn, fastest of %d)" % (best, args.repeats))
    print("ratio sklearn / safepath:  %.1fx" % (best / ours_s))
    print("agreement: NLML rel. diff %.1e, gradient max rel. diff %.1e" % (rel_nlml, rel_grad))
    if rel_nlml > 1e-8 or rel_grad > 1e-6:
        print("error: the two implementations disagree", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

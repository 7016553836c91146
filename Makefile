# Thin wrapper over CMake so the README's commands are short and the same on
# every machine. BUILD can be overridden (e.g. make test BUILD=build-asan).
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build test reproduce reproduce-quick timing compare compare-kernels clean

all: build

deps:
	scripts/install-deps

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD)

# The whole pipeline on the reduced presets (about two minutes), into reports/quick/.
reproduce-quick: build
	scripts/reproduce --quick --build $(BUILD)

# Every figure and table of the paper, into reports/ (resumable).
reproduce: build
	scripts/reproduce --build $(BUILD)

# Google Benchmark timings (build/bench/timing) into reports/data/timing.json,
# reports/tables/timing.md and reports/figures/timing_*.png. TIMING_FLAGS adds
# flags, e.g. make timing TIMING_FLAGS="--repetitions 3" or "--quick".
TIMING_FLAGS ?=
timing: build
	scripts/timing --build $(BUILD) --out reports $(TIMING_FLAGS)

# safepath beside scikit-learn (NLML + gradient, full fits) and the Cholesky
# beside the measured GEMM rate, one run on one machine: reports/tables/compare.{md,csv}.
COMPARE_FLAGS ?=
compare: build
	/usr/bin/python3 scripts/compare_sklearn.py --binary $(BUILD)/bench/gp_fit --timing $(BUILD)/bench/timing --tables reports/tables $(COMPARE_FLAGS)

# A new kernel beside the baselines, on RMSE and on the regret of the paths it
# yields: reports/compare-kernels/tables/kernel_compare.md. E.g.
#   make compare-kernels KERNELS=matern1,matern_add,se SEEDS=1,2,3
#   make compare-kernels KERNELS='matern_add,sum(scale(matern3),scale(matern5))'  (expressions: no rebuild)
KERNELS ?= matern_add,matern3,se
SEEDS ?= 1,2,3
compare-kernels: build
	scripts/compare-kernels --kernels '$(KERNELS)' --seeds $(SEEDS) --build $(BUILD)

# Thin wrapper over CMake so the README's commands are short and the same on
# every machine. BUILD can be overridden (e.g. make test BUILD=build-asan).
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure tests-configured build pipeline install test test-unit reproduce reproduce-quick timing compare compare-kernels clean

all: build

deps:
	scripts/install-deps

# A new build folder is configured with CMAKE_FLAGS; an existing one is
# reconfigured whenever CMAKE_FLAGS differs from the last flags given to it
# (kept in $(BUILD)/.make-cmake-flags), so e.g. CMAKE_FLAGS=-DSAFEPATH_NATIVE=ON
# takes effect. Without CMAKE_FLAGS an existing folder keeps its cache.
configure:
	@if [ ! -f $(BUILD)/CMakeCache.txt ] || \
	    { [ -n "$(CMAKE_FLAGS)" ] && [ "$$(cat $(BUILD)/.make-cmake-flags 2>/dev/null)" != "$(CMAKE_FLAGS)" ]; }; then \
	  echo "cmake -S . -B $(BUILD) $(CMAKE_FLAGS)" && cmake -S . -B $(BUILD) $(CMAKE_FLAGS) && \
	  printf '%s' "$(CMAKE_FLAGS)" > $(BUILD)/.make-cmake-flags; \
	fi

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Installs what the tests need (a no-op when present), configures again if the
# folder was configured without GoogleTest (e.g. after install-deps --pipeline),
# and fails rather than pass with no tests.
test: tests-configured
	cmake --build $(BUILD) -j $(JOBS)
	cd $(BUILD) && ctest --output-on-failure --no-tests=error -j $(JOBS)

# In order, whatever make's -j: the packages, then the folder, then GoogleTest in it.
tests-configured:
	scripts/install-deps
	@$(MAKE) --no-print-directory configure
	@[ -f $(BUILD)/tests/CTestTestfile.cmake ] || { echo "cmake -S . -B $(BUILD)" && cmake -S . -B $(BUILD); }

# The unit tier alone: builds the library and its unit tests, no driver, and
# runs the tests labelled unit (tests/unit/, the layering check); make test runs
# every tier (unit, slow, cli, e2e, install).
test-unit: tests-configured
	cmake --build $(BUILD) -j $(JOBS) --target safepath_unit_tests
	cd $(BUILD) && ctest -L '^unit$$' --output-on-failure -j $(JOBS)

clean:
	rm -rf $(BUILD)

# The library, headers, scenarios and safepathConfig.cmake under PREFIX
# (examples/consumer shows a project that uses them).
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The programs the pipeline runs (its drivers and the timing suite), no test:
# make build and make test build the rest.
pipeline: configure
	cmake --build $(BUILD) -j $(JOBS) --target safepath_pipeline

# The whole pipeline on the reduced presets (about 2 min on 2 cores once built), into reports/quick/.
reproduce-quick: pipeline
	scripts/reproduce --quick --build $(BUILD)

# Every figure and table of the paper, into reports/ (resumable).
reproduce: pipeline
	scripts/reproduce --build $(BUILD)

# Google Benchmark timings (build/bench/timing) into reports/data/timing.json,
# reports/tables/timing.md and reports/figures/timing_*.png. TIMING_FLAGS adds
# flags, e.g. make timing TIMING_FLAGS="--repetitions 3" or "--quick".
TIMING_FLAGS ?=
timing: pipeline
	scripts/timing --build $(BUILD) --out reports $(TIMING_FLAGS)

# safepath beside scikit-learn (NLML + gradient, full fits) and the Cholesky
# beside the measured GEMM rate, one run on one machine: reports/tables/compare.{md,csv}.
COMPARE_FLAGS ?=
compare: pipeline
	cmake --build $(BUILD) -j $(JOBS) --target safepath_gp_fit
	/usr/bin/python3 scripts/compare_sklearn.py --binary $(BUILD)/bench/gp_fit --timing $(BUILD)/bench/timing --tables reports/tables $(COMPARE_FLAGS)

# A new kernel beside the baselines, on RMSE and on the regret of the paths it
# yields: reports/compare-kernels/tables/kernel_compare.md. E.g.
#   make compare-kernels KERNELS=matern1,matern_add,se SEEDS=1,2,3
#   make compare-kernels KERNELS='matern_add,sum(scale(matern3),scale(matern5))'  (expressions: no rebuild)
KERNELS ?= matern_add,matern3,se
SEEDS ?= 1,2,3
compare-kernels: pipeline
	scripts/compare-kernels --kernels '$(KERNELS)' --seeds $(SEEDS) --build $(BUILD)

.PHONY: arena compare-builds

# The path study as OMPL benchmark logs (reports/data/ompl/*.log, written from
# paths.csv and paths_timing.csv) and, through OMPL's ompl_benchmark_statistics,
# the SQLite database Planner Arena opens: reports/data/paths_arena.db.
arena: pipeline
	cmake --build $(BUILD) -j $(JOBS) --target safepath_ompl_log
	scripts/arena --build $(BUILD) --data reports/data --db reports/data/paths_arena.db

# Two builds (or two Google Benchmark JSONs) through Google Benchmark's
# compare.py, Mann-Whitney U p-values included: reports/tables/compare_builds.{md,csv}.
# Builds take turns, REPETITIONS (>= 9) runs each of scripts/timing's quick subset.
#   make compare-builds A=build B=build-native [REPETITIONS=15] [COMPARE_BUILDS_FLAGS="--filter all"]
A ?= build
B ?=
REPETITIONS ?= 9
COMPARE_BUILDS_FLAGS ?=
compare-builds:
	scripts/compare-builds --a "$(A)" --b "$(B)" --repetitions $(REPETITIONS) --tables reports/tables $(COMPARE_BUILDS_FLAGS)

# Thin wrapper over CMake so the README's commands are short and the same on
# every machine. BUILD can be overridden (e.g. make test BUILD=build-asan).
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build test reproduce reproduce-quick clean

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

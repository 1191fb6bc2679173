# The README's commands. `make run` and `make test` install what they need, build, and run.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# The plots use Debian's python3-h5py and python3-matplotlib, so Debian's interpreter.
PLOT_PYTHON ?= /usr/bin/python3

.PHONY: deps build run test test-fast bench peers clean

deps:
	bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

# The main job on its built-in default: the packing scene (campaigns arrive with their issue).
run: build
	$(BUILD)/bin/rubble run scenes/packing.toml --out out/packing
	$(PLOT_PYTHON) scripts/plots/plot_run.py out/packing

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

# Unit and CLI tests only (skips the validation label).
test-fast: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) -LE validation

bench: build
	bash scripts/install-deps.sh --peers
	bash benchmarks/run_all.sh $(BUILD)

clean:
	rm -rf $(BUILD)

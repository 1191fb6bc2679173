# The README's commands. `make run` and `make test` install what they need, build, and run.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: deps build rubble run test test-fast bench peers clean

deps:
	bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS)

# The executable alone (no tests, no benchmarks): what `make run` needs.
rubble: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j$(JOBS) --target rubble

# The main job on its built-in default: the quick campaign (16 GF samples of the building impact at
# 0.3 m, analysis and report). A finished campaign is kept: `make run` again only redraws its report.
run: rubble
	if [ -f out/campaign/campaign.toml ]; then \
	  $(BUILD)/bin/rubble campaign --preset quick --jobs $(JOBS) --out out/campaign --resume; \
	else \
	  $(BUILD)/bin/rubble campaign --preset quick --jobs $(JOBS) --out out/campaign; \
	fi
	@echo "report: out/campaign/report.md"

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

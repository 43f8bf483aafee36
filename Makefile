# Two commands do everything on a fresh Debian 12 machine (README):
#   make demo   install, build (release), run the paper's scenario, print where the report is
#   make test   install, build (ASan + UBSan), run every test; GUI-less Release build; fuzzers
PRESET ?= release
JOBS ?= $(shell nproc)
DEMO_SCENARIO ?= scenarios/paper-8x8-soil.yaml
DEMO_OUT ?= out/demo
# Extra configure options, e.g. CMAKE_ARGS=-DIWDSIM_BROWSER_TEST=OFF (README, Development).
CMAKE_ARGS ?=
# Seconds of each loader fuzz target's run in `make test` (docs/fuzzing.md).
FUZZ_SECONDS ?= 60

.PHONY: all deps build test test-debug test-asan bench bench-python bench-campaign bench-compare bench-solver bench-drive-soak validation demo format format-check clean

all: build

deps:
	bash scripts/install-deps.sh

build: deps
	cmake --preset $(PRESET) $(CMAKE_ARGS)
	cmake --build --preset $(PRESET) -j $(JOBS)

# One sanitised build runs every test (ASan + UBSan at -O1 with line tables, CMakePresets.json: it
# catches what a Debug build would, runs faster, and compiles in half the time of -O2 -g). Then the GUI-less Release build, which also runs the tests that need an
# unsanitised, optimised process (RELEASE_TESTS: the pinned hash of the paper run), and builds
# the benchmarks; then the loaders' fuzz targets.
RELEASE_TESTS ?= Session.PaperRunTimeseriesHasThePinnedHash
test: deps format-check
	cmake --preset asan $(CMAKE_ARGS)
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)
	@echo "GUI-less Release build (IWDSIM_WINDOW=OFF: servers and campaigns build without SDL or OpenGL)"
	cmake -S . -B build/nowindow -G Ninja -DCMAKE_BUILD_TYPE=Release -DIWDSIM_WERROR=ON \
	  -DIWDSIM_WINDOW=OFF -DIWDSIM_BROWSER_TEST=OFF -DIWDSIM_BENCH=ON \
	  -DPython_EXECUTABLE=/usr/bin/python3 $(CMAKE_ARGS)
	cmake --build build/nowindow -j $(JOBS) --target iwdsim test_sim iwdsim_benches iwdsim_python
	./build/nowindow/tests/test_sim --gtest_filter='$(RELEASE_TESTS)'
	@echo "Python module (docs/python.md): its tests, against this build's iwdsim"
	PYTHONPATH=build/nowindow/python IWDSIM_EXE=build/nowindow/src/iwdsim \
	  /usr/bin/python3 -m pytest python/tests -q -p no:cacheprovider
	./build/nowindow/src/iwdsim run scenarios/demo-8x8-open-loop.yaml -o build/nowindow/demo > /dev/null
	./build/nowindow/src/iwdsim drive scenarios/paper-8x8-soil.yaml 2>&1 | grep -q "built without the window"
	@echo "Fuzz targets of the loaders (docs/fuzzing.md): clang, libFuzzer, $(FUZZ_SECONDS) s each"
	cmake --preset fuzz -DIWDSIM_FUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build --preset fuzz -j $(JOBS)
	ctest --preset fuzz -j $(JOBS)

# The whole suite in a Debug build (no sanitizers), for a debugger: make test-debug
test-debug: deps
	cmake --preset debug $(CMAKE_ARGS)
	cmake --build --preset debug -j $(JOBS)
	ctest --preset debug -j $(JOBS)

# The sanitised suite alone (make test runs it first)
test-asan: deps
	cmake --preset asan $(CMAKE_ARGS)
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

bench: PRESET = release
bench: build
	./build/release/bench/bench_vehicle
	./build/release/bench/bench_route
	./build/release/bench/bench_solver

# What a step costs from Python over C++ (docs/python.md, "What a step costs"): make bench-python
bench-python: PRESET = release
bench-python: build
	cmake --build --preset release -j $(JOBS) --target iwdsim_python
	PYTHONPATH=build/release/python /usr/bin/python3 python/bench/bench_step.py

# Real-time soak of `iwdsim drive` on llvmpipe (docs/drive.md): make bench-drive-soak [SOAK_S=600]
SOAK_S ?= 600
bench-drive-soak: PRESET = release
bench-drive-soak: build
	bash scripts/drive-soak.sh build/release/src/iwdsim $(SOAK_S)

# Campaign throughput (docs/campaigns.md §7): make bench-campaign [CAMPAIGN_JOBS=1000]
CAMPAIGN_JOBS ?= 1000
bench-campaign: PRESET = release
bench-campaign: build
	bash scripts/bench-campaign.sh build/release/src/iwdsim $(CAMPAIGN_JOBS)

demo: PRESET = release
demo: build
	./build/release/src/iwdsim run $(DEMO_SCENARIO) -o $(DEMO_OUT)
	@echo
	@echo "report: $(abspath $(DEMO_OUT))/report.html (open it in a browser; it needs no network)"
	@echo "Python (docs/python.md): PYTHONPATH=$(abspath build/release/python) /usr/bin/python3"
	@echo "  >>> import iwdsim"
	@echo "  >>> r = iwdsim.run(iwdsim.load_scenario('$(DEMO_SCENARIO)', overrides={'stop.distance_m': 200}))"
	@echo "  >>> r.summary['energy']['kwh_per_km'], r.timeseries['speed_kmh'].max()"

# Wall time of the paper run against an earlier commit, interleaved runs in one go:
#   make bench-compare BASELINE=ea21ced [RUNS=11] [SCENARIO=...]
BASELINE ?= HEAD~1
RUNS ?= 11
SCENARIO ?= scenarios/paper-8x8-soil.yaml
bench-compare: PRESET = release
bench-compare: build
	rm -rf build/baseline && git worktree prune
	git worktree add --detach build/baseline $(BASELINE)
	cmake -S build/baseline -B build/baseline/build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DIWDSIM_BENCH=OFF
	cmake --build build/baseline/build -j $(JOBS) --target iwdsim
	bash scripts/bench-compare.sh build/baseline/build/src/iwdsim build/release/src/iwdsim $(SCENARIO) $(RUNS)

# Solver throughput against an earlier commit (docs/performance.md §1), interleaved runs and the
# Google Benchmark figures of both builds (this commit's bench/bench_solver.cpp built in both):
#   make bench-solver BASELINE=c98c10b [RUNS=7]
bench-solver: PRESET = release
bench-solver: build
	rm -rf build/baseline-solver && git worktree prune
	git worktree add --detach build/baseline-solver $(BASELINE)
	cp bench/bench_solver.cpp build/baseline-solver/bench/
	mkdir -p build/baseline-solver/bench/scenarios && cp bench/scenarios/*.yaml build/baseline-solver/bench/scenarios/
	cmake -S build/baseline-solver -B build/baseline-solver/build -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF -DIWDSIM_BENCH=ON -DIWDSIM_WINDOW=OFF
	cmake --build build/baseline-solver/build -j $(JOBS) --target iwdsim bench_solver
	bash scripts/bench-solver.sh build/baseline-solver/build/src/iwdsim build/release/src/iwdsim $(RUNS) build/baseline-solver/build/bench/bench_solver build/release/bench/bench_solver

validation: PRESET = release
validation: build
	./build/release/bench/paper_validation

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp' '*.cxx')

# Layout is part of the tests: clang-format (from install-deps) must have nothing to change.
format-check: deps
	clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp' '*.cxx')

clean:
	rm -rf build out

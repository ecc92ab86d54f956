# The two commands: `make demo` (set up, build, solve the paper's scenarios) and `make test`
# (set up, build, run every C++ and Python test). Both install what is missing first: Debian's
# packages, and the Python packages into the project's own virtual environment (.venv), never into
# the system's Python, whose other packages may pin other versions of what the tests need. pip runs
# with -qq: its errors only (a machine's pip configuration may warn of index folders it lacks).
VENV ?= .venv
PYTHON := $(VENV)/bin/python
export PATH := $(CURDIR)/$(VENV)/bin:$(PATH)
BUILD ?= build/cpp

.PHONY: setup cpp python demo test sdist-check light sanitize tsan firmware

setup:
	VENV=$(VENV) bash scripts/setup.sh

cpp: setup
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD)

python: setup
	$(PYTHON) -m pip install -qq --disable-pip-version-check --no-build-isolation .

demo: python
	$(PYTHON) examples/01_paper_scenario.py

test: cpp python
	ctest --test-dir $(BUILD) --output-on-failure --parallel 2
	$(PYTHON) -m pytest -n auto

# As Python users install: the sdist, a wheel built from it with build isolation, and that wheel with
# its test extra in a new virtual environment, where the example, the console script and pytest run.
sdist-check: setup
	PYTHON=$(PYTHON) bash scripts/check_sdist.sh

# The light layer alone, where Ipopt cannot be found (pkg-config pointed at an empty folder): it
# must configure, build, pass its tests and install with Eigen only.
light: setup
	mkdir -p build/no-pkgconfig
	env PKG_CONFIG_LIBDIR=$(CURDIR)/build/no-pkgconfig PKG_CONFIG_PATH=$(CURDIR)/build/no-pkgconfig \
	  cmake -S . -B build/light -G Ninja -DCMAKE_BUILD_TYPE=Release -DOMNITRAJ_BUILD_SOLVER=OFF
	cmake --build build/light
	env PKG_CONFIG_LIBDIR=$(CURDIR)/build/no-pkgconfig PKG_CONFIG_PATH=$(CURDIR)/build/no-pkgconfig \
	  ctest --test-dir build/light --output-on-failure --parallel 2

# The C++ tests once more under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer
# (the examples, which call what the tests check, run in make test), built at -Og -g1: a sanitizer
# needs line numbers, not an optimizer's best (-Og compiles in two thirds of -O1's time, which the
# instrumentation of both sanitizers doubles). The sanitizer builds compile the library's sources a
# few to a unit (CMake's unity build): Eigen's templates are then instantiated once per unit rather
# than per file, a third less compilation; that each file compiles alone, make test's build shows.
UNITY := -DCMAKE_UNITY_BUILD=ON
sanitize: setup
	cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=None -DOMNITRAJ_BUILD_BENCHMARKS=OFF \
	  -DOMNITRAJ_BUILD_EXAMPLES=OFF $(UNITY) \
	  -DCMAKE_CXX_FLAGS="-Og -g1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
	cmake --build build/sanitize
	OMNITRAJ_QUICK=1 ctest --test-dir build/sanitize --output-on-failure --parallel 2 -E package

# The concurrency test under ThreadSanitizer (only it: the other tests are single-threaded).
tsan: setup
	cmake -S . -B build/tsan -G Ninja -DCMAKE_BUILD_TYPE=None -DOMNITRAJ_BUILD_BENCHMARKS=OFF \
	  -DOMNITRAJ_BUILD_EXAMPLES=OFF $(UNITY) -DCMAKE_CXX_FLAGS="-Og -g1 -fsanitize=thread"
	cmake --build build/tsan --target test_threads
	OMNITRAJ_QUICK=1 build/tsan/tests/cpp/test_threads

# The light and planning layers cross-compiled for a Cortex-M7 and a Cortex-M4F, the firmware examples
# (certify, plan) run on QEMU's emulated boards (mps2-an500, mps2-an386) and compared with the
# host's to the last digit.
firmware: setup
	bash scripts/firmware.sh

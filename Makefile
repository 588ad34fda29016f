# The two commands of the README (`make run`, `make test`) and a few more, over the CMake presets.
# Each target first installs any missing Debian package (scripts/setup-deps is quiet when all is there).
JOBS   ?= $(shell nproc)
STC    := build/default/app/stc
CTEST_ARGS ?=

.PHONY: run test asan-test deps configure build clean

run: build
	$(STC) gas isentropic --mach 1.8

test: build
	ctest --preset default -j $(JOBS) $(CTEST_ARGS)

asan-test: deps
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS) $(CTEST_ARGS)

deps:
	@scripts/setup-deps

configure: deps
	@cmake --preset default >/dev/null

build: configure
	@cmake --build --preset default -j $(JOBS)

clean:
	rm -rf build

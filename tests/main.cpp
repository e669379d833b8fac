// SPDX-License-Identifier: Apache-2.0
// tests/main.cpp — the doctest entry point (one test binary, every area registered with ctest).
//
// The bad-scene corpus holds scenes over a 1 GiB memory budget (tests/bad_scenes/*_over_budget):
// the budget is fixed here, unless the environment sets it, so that a run of the binary on its
// own refuses them at the same element as ctest does on every machine, whatever its memory.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

#include <cstdlib>

int main(int argc, char** argv) {
    ::setenv("LANECAST_MAX_MEMORY", "1G", 0);
    return doctest::Context(argc, argv).run();
}

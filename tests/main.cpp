// tests/main.cpp — the doctest entry point (one test binary, every area registered with ctest).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

// Catch2's runner for the ThreadSanitizer build.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

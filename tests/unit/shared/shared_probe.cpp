// A test that needs ../shared and does nothing else, for require_shared_test.cpp.
#include "common/paths.h"
#include <gtest/gtest.h>

TEST(SharedProbe, NeedsShared) { LP_REQUIRE_SHARED(); }

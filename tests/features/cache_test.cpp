#include <gtest/gtest.h>

TEST(Placeholder, cache) { SUCCEED(); }

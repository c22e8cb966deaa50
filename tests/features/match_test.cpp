#include <gtest/gtest.h>

TEST(Placeholder, match) { SUCCEED(); }

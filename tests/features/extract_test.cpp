#include <gtest/gtest.h>

TEST(Placeholder, extract) { SUCCEED(); }

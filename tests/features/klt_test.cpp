#include <gtest/gtest.h>

TEST(Placeholder, klt) { SUCCEED(); }

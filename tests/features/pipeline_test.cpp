#include <gtest/gtest.h>

TEST(Placeholder, pipeline) { SUCCEED(); }

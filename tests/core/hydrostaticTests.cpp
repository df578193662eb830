#include <gtest/gtest.h>
TEST(Placeholder, Pending) { GTEST_SKIP(); }

// The experiment registry and its argument access.
#include <gtest/gtest.h>

#include "experiments/experiments.h"

namespace hl {
namespace {

TEST(Experiments, RegistryAndArguments) {
  const Experiment* e = findExperiment("bon-fields");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(findExperiment("nope"), nullptr);
  EXPECT_NE(experimentNames().find("bon-fields"), std::string::npos);
  ExperimentArgs a = defaultArgs(*e);
  EXPECT_EQ(a.integer("trials", 1, 1000000), 400);
  EXPECT_FALSE(a.flag("no-timings"));
  a.values["trials"] = "x";
  EXPECT_THROW(a.integer("trials", 1, 10), std::invalid_argument);
  a.values["trials"] = "11";
  try {
    a.integer("trials", 1, 10);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("--trials"), std::string::npos);
  }
  a.values["methods"] = "alv, grad-nw";
  EXPECT_EQ(a.list("methods"), (std::vector<std::string>{"alv", "grad-nw"}));
  a.values["methods"] = "alv,,grad-nw";
  EXPECT_THROW(a.list("methods"), std::invalid_argument);
  EXPECT_THROW(a.text("undeclared"), std::invalid_argument);
}

}  // namespace
}  // namespace hl

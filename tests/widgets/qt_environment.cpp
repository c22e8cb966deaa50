// One QApplication for the whole test program (gtest_main provides main()). It is created
// before the first test and destroyed after the last, on the main thread.
#include <gtest/gtest.h>
#include <QApplication>

namespace {

class QtEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    // Running the binary by hand (not through ctest) needs no display either.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    app_ = new QApplication(argc_, argv_);
  }
  void TearDown() override {
    delete app_;
    app_ = nullptr;
  }

 private:
  // QApplication keeps references to these for its whole life.
  static inline int argc_ = 1;
  static inline char name_[] = "widgets_test";
  static inline char* argv_[] = {name_, nullptr};
  QApplication* app_ = nullptr;
};

[[maybe_unused]] ::testing::Environment* const kQtEnvironment = ::testing::AddGlobalTestEnvironment(new QtEnvironment);

}  // namespace

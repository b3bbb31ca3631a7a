// The main of the test executables that make backends by name: registers every built backend in
// BackendRegistry::global() once, explicitly, as a program must (nothing registers itself).
#include <gtest/gtest.h>

#include "screwik/backends.hpp"

int main(int argc, char** argv) {
  screwik::register_builtin_backends();
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

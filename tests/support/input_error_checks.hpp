// The check of an InputError's message, shared by the tests of checked inputs.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "screwik/error.hpp"

namespace screwik::test {

// `make` throws InputError, and its message mentions `mention` (a field, a flag, a value).
inline void expect_input_error(const std::function<void()>& make, const std::string& mention) {
  try {
    make();
    ADD_FAILURE() << "no error; expected one mentioning '" << mention << "'";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(mention), std::string::npos) << error.what();
  }
}

}  // namespace screwik::test

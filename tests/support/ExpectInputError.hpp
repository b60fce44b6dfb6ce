// expectInputErrorNaming: a test helper for the "bad input names its file" rule.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/InputError.hpp"

namespace pendular::test {

/// Expects f() to throw an io::InputError whose message names path and contains part.
template <class F>
void expectInputErrorNaming(F&& f, const std::filesystem::path& path, const std::string& part) {
    try {
        f();
        ADD_FAILURE() << "no InputError";
    } catch (const io::InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(path.string()), std::string::npos) << message;
        EXPECT_NE(message.find(part), std::string::npos) << message;
    }
}

}  // namespace pendular::test

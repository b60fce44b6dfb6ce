// Error in user input (case files, command line, checkpoints): reported with exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace pendular::io {

/// Thrown for any bad user input. The message names the file, the key, the offending value
/// and the allowed range; applications print it and exit with status 2 before any step runs.
class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace pendular::io

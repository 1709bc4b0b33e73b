#pragma once
// Errors a user can fix (bad scene, bad mesh, bad data). main() prints what() and exits with 2, without
// a stack trace. Messages name the file, line, key path, what was expected and what was found.
#include <stdexcept>
#include <string>

namespace rasp {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace rasp

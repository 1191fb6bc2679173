// Bad analysis input, refused at the boundary with the file and row at fault in its message:
// "FILE: row R (line L): COLUMN = VALUE: WHY" (the CLI turns it into exit code 2).
#pragma once

#include <stdexcept>

namespace rubble::analysis {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace rubble::analysis

#pragma once
// What this program was built from. Defined in a file CMake generates at configure time
// (sandbox/core/build_info.cpp.in), so that only that one file is recompiled when the version changes.

namespace rasp {

/// `git describe --always --dirty --tags` of the source tree at configure time ("unknown" outside git).
const char* gitVersion();
/// The source tree's absolute path (the plotting scripts of tools/ are run from there).
const char* sourceDir();

}  // namespace rasp

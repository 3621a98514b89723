#pragma once
// Which build made an output: the release, the commit (git describe, with
// "-dirty" for uncommitted changes), the build type and the compiler.
namespace emps {
const char* version();
const char* commit();
const char* buildType();
const char* compiler();
}  // namespace emps

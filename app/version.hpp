#pragma once
// Which build made an output: the release and the commit (git describe).
namespace emps {
const char* version();
const char* commit();
}  // namespace emps

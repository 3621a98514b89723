#include "app/version.hpp"

#include "emps_commit.hpp"

namespace emps {
const char* version() { return EMPS_VERSION; }
const char* commit() { return EMPS_COMMIT; }
const char* buildType() { return EMPS_BUILD_TYPE; }
const char* compiler() { return EMPS_COMPILER; }
}  // namespace emps

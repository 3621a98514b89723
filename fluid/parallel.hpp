#pragma once
// OpenMP thread count and index, also without OpenMP (one thread).
#ifdef _OPENMP
#include <omp.h>
#endif

namespace emps {

inline int threadCount() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

inline int threadIndex() {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

}  // namespace emps

// SPDX-License-Identifier: MIT
#pragma once
/// OpenMP glue. edem uses OpenMP when the including program is compiled with it
/// (-fopenmp, or CMake's OpenMP::OpenMP_CXX); otherwise every pragma vanishes and the
/// library is serial. No header of edem requires OpenMP.

#ifdef _OPENMP
#include <omp.h>
#define EDEM_OMP(directive) _Pragma(#directive)
#else
#define EDEM_OMP(directive)
#endif

#include <cstddef>

namespace edem::detail {

/// True when this translation unit was compiled with OpenMP.
inline constexpr bool have_openmp =
#ifdef _OPENMP
    true;
#else
    false;
#endif

inline int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

/// Threads of the current team (1 outside a parallel region or without OpenMP).
inline int team_size() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

/// Threads OpenMP would use by default (1 without OpenMP).
inline int default_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace edem::detail

// SPDX-License-Identifier: MIT
#pragma once
/// OpenMP glue. edem uses OpenMP when the including program is compiled with it
/// (-fopenmp, or CMake's OpenMP::OpenMP_CXX); otherwise every pragma vanishes and the
/// library is serial. No header of edem requires OpenMP.
///
/// Templates whose bodies differ with and without OpenMP (this file's functions, the force
/// assemblies, the model, the specimens that hold a model) are declared inside
/// EDEM_PARALLEL_NAMESPACE_BEGIN / _END: an inline namespace `omp` or `serial` chosen by
/// _OPENMP. Code names them as before (edem::model, ...), but a translation unit built with
/// -fopenmp and one built without instantiate different entities (edem::omp::model and
/// edem::serial::model), so one program may link both without an ODR violation: each keeps
/// its own definitions (docs/architecture.md section 6).

#ifdef _OPENMP
#include <omp.h>
#define EDEM_OMP(directive) _Pragma(#directive)
#define EDEM_PARALLEL_NAMESPACE_BEGIN inline namespace omp {
#else
#define EDEM_OMP(directive)
#define EDEM_PARALLEL_NAMESPACE_BEGIN inline namespace serial {
#endif
#define EDEM_PARALLEL_NAMESPACE_END }

#include <cstddef>

namespace edem::detail {
EDEM_PARALLEL_NAMESPACE_BEGIN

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

EDEM_PARALLEL_NAMESPACE_END
}  // namespace edem::detail

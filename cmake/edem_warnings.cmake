# SPDX-License-Identifier: MIT
#
# edem_target_warnings(<target>)
#
# Strict warnings for edem's OWN targets (tests, examples, benchmarks). Never call it on the
# `edem` library target: its usage requirements would push our warning policy onto users.
# Third-party headers (Eigen, doctest, benchmark) come from imported targets, hence are
# SYSTEM includes and stay quiet.
function(edem_target_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wconversion)
    if(EDEM_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE -Werror)
      # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++'s std::variant/std::vector
      # at -O2 (e.g. on variant::emplace/push_back); keep it visible but not fatal.
      if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        target_compile_options(${target} PRIVATE -Wno-error=maybe-uninitialized)
      endif()
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4 /permissive-)
    if(EDEM_WARNINGS_AS_ERRORS)
      target_compile_options(${target} PRIVATE /WX)
    endif()
  endif()
endfunction()

# edem_target_speed(<target>)
#
# Code-generation flags for edem's own programs (tests, examples, benchmarks): the step's
# kernels vectorise across springs only when sqrt need not set errno (GCC and Clang keep a
# scalar call otherwise). -fno-math-errno changes no result, only errno. Users get the same
# speed by adding it to their own targets (README, "Speed").
function(edem_target_speed target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -fno-math-errno)
  endif()
endfunction()

# SPDX-License-Identifier: MIT
# cmake -DPREFIX=<install prefix> -DINCLUDEDIR=include -DDOCDIR=share/doc/edem -P check_installed.cmake
# What `cmake --install` puts into the prefix: the library's headers, the documentation the
# headers cite and the licence; not the examples' own headers (examples/support/), which are
# not part of the library.
if(NOT IS_ABSOLUTE "${PREFIX}" OR NOT INCLUDEDIR OR NOT DOCDIR)
  message(FATAL_ERROR "pass -DPREFIX=<absolute install prefix> -DINCLUDEDIR=... -DDOCDIR=...")
endif()
set(_doc "${PREFIX}/${DOCDIR}")
foreach(f IN ITEMS
    "${PREFIX}/${INCLUDEDIR}/edem/edem.hpp"
    "${PREFIX}/${INCLUDEDIR}/edem/io/vtk.hpp"
    "${PREFIX}/${INCLUDEDIR}/edem/io/csv.hpp"
    "${PREFIX}/${INCLUDEDIR}/edem/io/checkpoint.hpp"
    "${PREFIX}/${INCLUDEDIR}/edem/testing/conformance.hpp"
    "${PREFIX}/${INCLUDEDIR}/edem/testing/benchmark.hpp"
    "${PREFIX}/${INCLUDEDIR}/edem/contact/contact_set.hpp"
    "${PREFIX}/${INCLUDEDIR}/edem/build/member_3d.hpp"
    "${_doc}/LICENSE"
    "${_doc}/method.md"
    "${_doc}/architecture.md"
    "${_doc}/contact.md"
    "${_doc}/members_3d.md")
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB_RECURSE _headers RELATIVE "${PREFIX}/${INCLUDEDIR}" "${PREFIX}/${INCLUDEDIR}/*")
foreach(h IN LISTS _headers)
  if(h MATCHES "(^edem_examples/|/json\\.hpp$|/svg\\.hpp$|/cli\\.hpp$|/foschi_nail\\.hpp$)")
    message(FATAL_ERROR "installed, but the examples' own header, not the library's: ${h}")
  endif()
endforeach()
list(LENGTH _headers _n)
message(STATUS "${_n} headers installed, documentation and licence in ${_doc}")

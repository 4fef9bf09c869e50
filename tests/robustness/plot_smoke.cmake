# SPDX-License-Identifier: MIT
# Smoke test of tools/plot_results.py on the examples' output folders, run as
#   cmake -DPYTHON=<python3 with matplotlib> -DSCRIPT=<tools/plot_results.py>
#         -DCASES="<dir>=<figure>,<figure>;<dir>=..." -P plot_smoke.cmake
# For every case: the script exits 0 and writes each named figure as a PNG of more than 5 kB
# (a blank or failed figure is smaller) and as a PDF.
foreach(case IN LISTS CASES)
  string(REPLACE "=" ";" parts "${case}")
  list(GET parts 0 dir)
  list(GET parts 1 figures)
  string(REPLACE "," ";" figures "${figures}")
  foreach(fig IN LISTS figures)
    file(REMOVE "${dir}/${fig}.png" "${dir}/${fig}.pdf")
  endforeach()
  execute_process(COMMAND "${PYTHON}" "${SCRIPT}" "${dir}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "plot_results.py ${dir}: exit ${rc}\n${out}${err}")
  endif()
  foreach(fig IN LISTS figures)
    foreach(ext IN ITEMS png pdf)
      if(NOT EXISTS "${dir}/${fig}.${ext}")
        message(FATAL_ERROR "plot_results.py ${dir}: ${fig}.${ext} not written\n${out}")
      endif()
    endforeach()
    file(SIZE "${dir}/${fig}.png" size)
    if(size LESS 5000)
      message(FATAL_ERROR "plot_results.py ${dir}: ${fig}.png has ${size} bytes: expected a figure")
    endif()
  endforeach()
  message(STATUS "${dir}: ${figures}")
endforeach()

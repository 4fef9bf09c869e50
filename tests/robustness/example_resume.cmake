# SPDX-License-Identifier: MIT
# Resume check of examples/shear_wall.cpp (--checkpoint-every / --resume), run as
#   cmake -DEXE=<shear_wall> -DOUT=<scratch dir> -P example_resume.cmake
# 1. an unbroken run A of a reduced wall with --checkpoint-every 20000 (the last checkpoint
#    is at step 280000 of 300000, after the nails started failing);
# 2. B = a copy of A's output as a killed run would leave it: the checkpoint, curve.csv cut in
#    the middle of a row past the checkpoint, failures.csv cut, summary/plots missing;
# 3. --resume on B; curve.csv, failures.csv, curve.svg, failures.svg must equal A's byte for
#    byte (the model state is restored bit for bit, the files rewritten up to the checkpoint
#    from the checkpoint's run record and continued).
if(NOT EXE OR NOT OUT)
  message(FATAL_ERROR "usage: cmake -DEXE=<shear_wall> -DOUT=<dir> -P example_resume.cmake")
endif()
set(opts --nail-spacing-mm 300 --cell-mm 300 --spacing-mm 300 --max-disp-mm 150
         --rate-mm-per-s 50 --vtk-every 0 --checkpoint-every 20000)
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${EXE}" --out "${OUT}/A" ${opts} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "unbroken run failed (${rc})")
endif()
file(MAKE_DIRECTORY "${OUT}/B")
file(COPY_FILE "${OUT}/A/checkpoint.edem" "${OUT}/B/checkpoint.edem")
file(READ "${OUT}/A/curve.csv" curve)
string(LENGTH "${curve}" n)
math(EXPR cut "${n} * 97 / 100")
string(SUBSTRING "${curve}" 0 ${cut} curve_cut)
file(WRITE "${OUT}/B/curve.csv" "${curve_cut}")
file(WRITE "${OUT}/B/failures.csv" "order,time_s,displacement_mm,kind,id,x_m,y_m\n1,0.5")
execute_process(COMMAND "${EXE}" --out "${OUT}/B" ${opts} --resume RESULT_VARIABLE rc
                OUTPUT_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resumed run failed (${rc}):\n${log}")
endif()
if(NOT log MATCHES "resumed from .* at step 280000")
  message(FATAL_ERROR "expected a resume at step 280000:\n${log}")
endif()
foreach(f curve.csv failures.csv curve.svg failures.svg)
  file(SHA256 "${OUT}/A/${f}" a)
  file(SHA256 "${OUT}/B/${f}" b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${f} of the resumed run differs from the unbroken run's")
  endif()
endforeach()
file(STRINGS "${OUT}/A/failures.csv" fails)
list(LENGTH fails nf)
if(nf LESS 3)
  message(FATAL_ERROR "the reduced wall should have failures before the last checkpoint")
endif()
message(STATUS "resume check passed: curve.csv, failures.csv and the plots are identical")
file(REMOVE_RECURSE "${OUT}")

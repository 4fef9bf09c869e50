# SPDX-License-Identifier: MIT
# ctest examples.refusals: the examples refuse nonsense before anything is created, and say
# what they refused. Every bad input below must exit with 2, print a message naming the
# option or file and the value as typed (and the unit where there is one), and leave no
# --out folder behind. Then: a short run that completes with undefined characteristic values
# exits with 3, and --resume on a finished checkpointed run says so (exit 0) and rewrites
# nothing.
#
#   cmake -DSHEAR_WALL=... -DCYCLIC_WALL=... -DWALL_EARTHQUAKE=... -DRESPONSE_SPECTRUM=...
#         -DWALL_IDA=... -DFOUR_POINT_BENDING=... -DOUT=dir -P refusals.cmake
cmake_minimum_required(VERSION 3.25)
foreach(v SHEAR_WALL CYCLIC_WALL WALL_EARTHQUAKE RESPONSE_SPECTRUM WALL_IDA FOUR_POINT_BENDING OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "refusals.cmake: -D${v}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
set(coarse --nail-spacing-mm 300 --cell-mm 300 --spacing-mm 300)

# refused(<exe> <regex> <args>...): exit code 2, stderr matching <regex>, no ${OUT}/run.
set(n 0)
function(refused exe regex)
  set(dir "${OUT}/run")
  file(REMOVE_RECURSE "${dir}")
  execute_process(COMMAND "${exe}" --out "${dir}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 120)
  get_filename_component(name "${exe}" NAME)
  string(REPLACE ";" " " shown "${ARGN}")
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "${name} ${shown}: exit ${rc}, expected 2 (refused)\n${out}\n${err}")
  endif()
  if(NOT err MATCHES "${regex}")
    message(FATAL_ERROR "${name} ${shown}: the message does not match '${regex}':\n${err}")
  endif()
  if(EXISTS "${dir}")
    message(FATAL_ERROR "${name} ${shown}: refused, but ${dir} was created")
  endif()
  message(STATUS "${name} ${shown}: ${err}")
endfunction()

# ----- numeric options out of range, in the option's unit
refused("${SHEAR_WALL}" "--d3-mm: -5 is out of range: expected > 0 \\[mm\\]" --d3-mm -5)
refused("${SHEAR_WALL}" "--max-disp-mm: 0 is out of range: expected > 0 \\[mm\\]" --max-disp-mm=0)
refused("${SHEAR_WALL}" "--vtk-every: -1 is out of range: expected >= 0" --vtk-every -1)
refused("${SHEAR_WALL}" "--checkpoint-every: '2.5' is not an integer" --checkpoint-every 2.5)
refused("${SHEAR_WALL}" "--h: 1.5 is out of range: expected \\[0, 1\\]" --h 1.5)
refused("${SHEAR_WALL}" "--cell-mm: 'abc' is not a finite number" --cell-mm abc)
refused("${SHEAR_WALL}" "--rate-mm-per-s: 'inf' is not a finite number" --rate-mm-per-s inf)
refused("${SHEAR_WALL}" "--tie-rod: 'rope' is not one of rod\\|roller" --tie-rod rope)
refused("${SHEAR_WALL}" "not expected: .*--d3mm" --d3mm 5)
refused("${CYCLIC_WALL}" "--amplitudes: 9 is out of range: expected \\[1, 7\\]" --amplitudes 9)
refused("${CYCLIC_WALL}" "--final-angle-inv: 0.5 is out of range" --final-angle-inv 0.5)
refused("${CYCLIC_WALL}" "--record-mm: -1 is out of range: expected > 0 \\[mm\\]" --record-mm -1)
refused("${WALL_EARTHQUAKE}" "--sample-ms: 0 is out of range: expected > 0 \\[ms\\]" --sample-ms 0)
refused("${WALL_EARTHQUAKE}" "--collapse-angle-inv: 0.5 is out of range: expected >= 1" --collapse-angle-inv 0.5)
refused("${WALL_EARTHQUAKE}" "--top-mass-kg: -100 is out of range: expected >= 0 \\[kg\\]" --top-mass-kg -100)
refused("${RESPONSE_SPECTRUM}" "--damping: 1 is out of range: expected \\[0, 1\\)" --damping 1)
refused("${RESPONSE_SPECTRUM}" "--periods: '-0.1'" --periods 0.1,-0.1)
refused("${WALL_IDA}" "--threads: -2 is out of range: expected >= 0" --threads -2)
refused("${WALL_IDA}" "--pga-grid: 'x'" --pga-grid 0.5,x)
refused("${FOUR_POINT_BENDING}" "--a_mm: 1000 is out of range: expected < span_mm / 2 = 900 \\[mm\\]" --a_mm 1000)

# ----- physically meaningless settings, refused with the reason
# 200 mm at 1e5 mm/s: 200 steps of 1e-5 s
refused("${SHEAR_WALL}" "--rate-mm-per-s: 100000 is too fast: .* 200 steps .* expected >= 1000"
        --rate-mm-per-s 100000)
# the particle-damping drag at h 0.08 and 10 mm/s: about 1.2 kN, over 10 % of 11.5 kN
refused("${SHEAR_WALL}" "--h: 0.08 with --rate-mm-per-s 10: the particle-damping drag would be about 1.2[0-9]* kN"
        --h 0.08)
refused("${CYCLIC_WALL}" "--h: 0.02 with --rate-mm-per-s 50: the particle-damping drag would be about"
        --h 0.02 --rate-mm-per-s 50)
refused("${CYCLIC_WALL}" "--rate-mm-per-s: 1e\\+06 is too fast" --rate-mm-per-s 1e6)
refused("${WALL_EARTHQUAKE}" "--format, --units and --component describe a RECORD file" --format at2)

# ----- files: named, not a stream error
refused("${WALL_EARTHQUAKE}" "RECORD '${OUT}': is a directory" "${OUT}" --format plain)
refused("${WALL_EARTHQUAKE}" "RECORD '${OUT}/none.txt': no such file" "${OUT}/none.txt" --format plain)
file(WRITE "${OUT}/bad.txt" "time accel\n0 x\n")
refused("${WALL_EARTHQUAKE}" "RECORD.*bad.txt" "${OUT}/bad.txt" --format plain --units g)
refused("${WALL_EARTHQUAKE}" "--format: record format 'wav'" "${OUT}/bad.txt" --format wav)
refused("${RESPONSE_SPECTRUM}" "RECORD '${OUT}': is a directory" "${OUT}" --format plain)
refused("${WALL_IDA}" "--records '${OUT}/none': no such directory" --records "${OUT}/none" --format plain)

# ----- a completed run whose characteristic values are undefined: exit 3, files written;
# checkpointed, so that --resume finds it finished
set(dir "${OUT}/short")
execute_process(COMMAND "${SHEAR_WALL}" --out "${dir}" ${coarse} --max-disp-mm 0.5 --vtk-every 0
                        --checkpoint-every 1000
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "a 0.5 mm drive should complete with undefined characteristic values, exit 3; exit ${rc}\n${out}\n${err}")
endif()
if(NOT EXISTS "${dir}/summary.json" OR NOT err MATCHES "characteristic values could not be evaluated")
  message(FATAL_ERROR "the short run wrote no summary.json or did not say why it exits with 3:\n${err}")
endif()
file(APPEND "${dir}/curve.csv" "a line that any rewrite of curve.csv removes\n")
file(SHA256 "${dir}/curve.csv" before)
execute_process(COMMAND "${SHEAR_WALL}" --out "${dir}" ${coarse} --max-disp-mm 0.5 --vtk-every 0 --resume
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--resume: the run in [^\n]* has finished")
  message(FATAL_ERROR "--resume on a finished run should say so and exit 0; exit ${rc}\n${out}\n${err}")
endif()
file(SHA256 "${dir}/curve.csv" after)
if(NOT before STREQUAL after)
  message(FATAL_ERROR "--resume on a finished run rewrote its files")
endif()
message(STATUS "finished run, --resume: ${out}")
file(REMOVE_RECURSE "${OUT}")

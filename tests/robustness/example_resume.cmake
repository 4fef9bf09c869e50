# SPDX-License-Identifier: MIT
# Resume check of an example's --checkpoint-every / --resume, run as
#   cmake -DEXAMPLE=<shear_wall|cyclic_wall|wall_earthquake> -DEXE=<its program> -DOUT=<scratch dir>
#         -P example_resume.cmake
# 1. an unbroken run A of a reduced case (below) with --checkpoint-every N: its last checkpoint
#    is taken where something has happened and more is to come (failures before and after it);
# 2. B = a copy of A's output as a killed run would leave it: the checkpoint, the curve cut in
#    the middle of a row past the checkpoint, failures.csv cut, the snapshots written before
#    the checkpoint plus a torn later one and a stale wall.pvd, summary and plots missing;
# 3. --resume on B: its log must say it resumed at the expected step with at least the
#    expected failures recorded (and fewer than A's total), and the files listed must equal
#    A's byte for byte (SHA256): the model state is restored bit for bit, the files rewritten
#    up to the checkpoint from the checkpoint's run record and continued; so must summary.json
#    but for its lines on the process (elapsed time, steps this run). Before that, a --resume
#    with another option must be refused (exit 2) naming it, leaving the files as they were.
if(NOT EXAMPLE OR NOT EXE OR NOT OUT)
  message(FATAL_ERROR "usage: cmake -DEXAMPLE=<name> -DEXE=<program> -DOUT=<dir> -P example_resume.cmake")
endif()
set(coarse --nail-spacing-mm 300 --cell-mm 300 --spacing-mm 300)
if(EXAMPLE STREQUAL "shear_wall")
  # 300000 steps; nail failures from t = 2.4718 s to 2.4844 s; a checkpoint every 247750
  # steps, so the last (and only) one is at 247750 (t = 2.4775 s) in the middle of the failure
  # cascade (4 before, 8 after); snapshots every 50000 steps: 5 before the checkpoint, those
  # at steps 250000 and 300000 after it.
  set(opts ${coarse} --max-disp-mm 150 --rate-mm-per-s 50 --vtk-every 50000 --checkpoint-every 247750)
  set(resume_step 247750)
  set(min_failures 3)
  set(snapshots 5)
  set(curve curve.csv)
  set(files curve.csv failures.csv curve.svg failures.svg)
elseif(EXAMPLE STREQUAL "cyclic_wall")
  # one cycle at each of the 7 amplitudes and the push to 1/15 rad at 50 mm/s: 1544445 steps;
  # a checkpoint every 1472000 steps, the last (and only) one at 1472000 (t = 14.72 s) in the
  # push, after the first nail failure (t = 14.702 s) and before the others (t = 14.746 s to
  # 14.750 s); the pinching nail hysteresis carries the state of all the cycles before.
  set(opts ${coarse} --rate-mm-per-s 50 --cycles 1 --checkpoint-every 1472000)
  set(resume_step 1472000)
  set(min_failures 1)
  set(snapshots 0)
  set(curve curve.csv)
  set(files curve.csv failures.csv cycles.csv envelope.csv hysteresis.svg)
elseif(EXAMPLE STREQUAL "wall_earthquake")
  # 6 s of synthetic record at 0.8 g: nail failures from t = 3.15 s, the run stops early at
  # twice the collapse angle at step 430000; checkpoints every 190000 steps, the last at
  # 380000 (t = 3.8 s) after 12 failures, 2 more after it (t = 3.845 s and 3.854 s); snapshots every 100000 steps:
  # 4 before the checkpoint, then step 400000 and the final shape at the stop.
  set(opts ${coarse} --noise-s 6 --quiet-s 1 --pga-g 0.8 --vtk-every 100000 --checkpoint-every 190000)
  set(resume_step 380000)
  set(min_failures 10)
  set(snapshots 4)
  set(curve drift.csv)
  set(files drift.csv failures.csv drift.svg)
else()
  message(FATAL_ERROR "example_resume.cmake: no resume case for '${EXAMPLE}'")
endif()

file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${EXE}" --out "${OUT}/A" ${opts} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "unbroken run failed (${rc}):\n${err}")
endif()

# ----- B: what a run killed after its last checkpoint leaves
file(MAKE_DIRECTORY "${OUT}/B")
file(COPY_FILE "${OUT}/A/checkpoint.edem" "${OUT}/B/checkpoint.edem")
file(READ "${OUT}/A/${curve}" text)
string(LENGTH "${text}" n)
math(EXPR cut "${n} - ${n} / 50 + 7")  # past the checkpoint's rows, inside a row
string(SUBSTRING "${text}" 0 ${cut} text)
file(WRITE "${OUT}/B/${curve}" "${text}")
file(READ "${OUT}/A/failures.csv" text LIMIT 60)
file(WRITE "${OUT}/B/failures.csv" "${text}")
set(vtps "")
if(snapshots GREATER 0)
  file(GLOB vtps RELATIVE "${OUT}/A" "${OUT}/A/vtk/*.vtp")
  list(SORT vtps)
  list(LENGTH vtps nv)
  if(NOT nv GREATER snapshots)
    message(FATAL_ERROR "expected snapshots after the checkpoint, A has ${nv}")
  endif()
  file(MAKE_DIRECTORY "${OUT}/B/vtk")
  math(EXPR last "${snapshots} - 1")
  foreach(k RANGE ${last})
    list(GET vtps ${k} f)
    file(COPY_FILE "${OUT}/A/${f}" "${OUT}/B/${f}")
  endforeach()
  list(GET vtps ${snapshots} f)
  file(WRITE "${OUT}/B/${f}" "<?xml version=\"1.0\"?>\n<VTKFile")  # torn
  file(COPY_FILE "${OUT}/A/wall.pvd" "${OUT}/B/wall.pvd")  # lists the snapshots to come
  list(APPEND files wall.pvd ${vtps})
endif()

# ----- a resume with another option is refused, naming it, before anything is written
execute_process(COMMAND "${EXE}" --out "${OUT}/B" ${opts} --h 0.5 --resume RESULT_VARIABLE rc
                OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--resume: .*checkpoint.edem was written with --h [0-9.e-]+ \\(given: 0.5\\)")
  message(FATAL_ERROR "a resume with another --h should fail naming it (exit ${rc}):\n${err}")
endif()
file(SIZE "${OUT}/B/${curve}" size)
if(NOT size EQUAL cut)
  message(FATAL_ERROR "the refused resume changed ${curve}")
endif()

# ----- the resume
execute_process(COMMAND "${EXE}" --out "${OUT}/B" ${opts} --resume RESULT_VARIABLE rc
                OUTPUT_VARIABLE log ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "resumed run failed (${rc}):\n${log}\n${err}")
endif()
if(NOT log MATCHES "resumed from [^\n]* at step ${resume_step} \\(t [^,]*, [0-9]+ samples, ([0-9]+) failures, ([0-9]+) snapshots\\)")
  message(FATAL_ERROR "expected a resume at step ${resume_step}:\n${log}")
endif()
set(failures_before ${CMAKE_MATCH_1})
if(NOT CMAKE_MATCH_2 EQUAL snapshots)
  message(FATAL_ERROR "the checkpoint holds ${CMAKE_MATCH_2} snapshots, expected ${snapshots}")
endif()
file(STRINGS "${OUT}/A/failures.csv" lines)
list(LENGTH lines nf)
math(EXPR failures_total "${nf} - 1")
if(failures_before LESS min_failures OR NOT failures_total GREATER failures_before)
  message(FATAL_ERROR "the checkpoint should come after at least ${min_failures} failures and "
                      "before the last one: ${failures_before} before it, ${failures_total} in all")
endif()
foreach(f IN LISTS files)
  if(NOT EXISTS "${OUT}/B/${f}")
    message(FATAL_ERROR "the resumed run wrote no ${f}")
  endif()
  file(SHA256 "${OUT}/A/${f}" a)
  file(SHA256 "${OUT}/B/${f}" b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "${f} of the resumed run differs from the unbroken run's")
  endif()
endforeach()
# summary.json: the same but for the lines on this process (time taken, steps it ran)
foreach(run A B)
  file(STRINGS "${OUT}/${run}/summary.json" summary_${run})
  list(FILTER summary_${run} EXCLUDE REGEX "\"(elapsed_s|cpu_s|steps_this_run|resumed_from_step)\":")
endforeach()
if(NOT summary_A STREQUAL summary_B)
  message(FATAL_ERROR "summary.json of the resumed run differs from the unbroken run's")
endif()
list(APPEND files summary.json)
list(LENGTH files nfiles)
message(STATUS "${EXAMPLE} resume check passed: resumed at step ${resume_step} after "
               "${failures_before} of ${failures_total} failures; ${nfiles} files identical")
# A's files stay: demo.plots draws them (examples/CMakeLists.txt)
file(REMOVE_RECURSE "${OUT}/B")

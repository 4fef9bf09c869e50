# SPDX-License-Identifier: MIT
# The opt-in soak run (EDEM_SOAK=ON, the `soak` preset): see soak_shear_wall.cc.
set(EDEM_SOAK_SECONDS 240 CACHE STRING "Duration of the soak run [s]")
add_executable(soak_shear_wall soak_shear_wall.cc)
target_link_libraries(soak_shear_wall PRIVATE edem::edem)
edem_target_warnings(soak_shear_wall)
add_test(NAME soak.shear_wall COMMAND soak_shear_wall --seconds ${EDEM_SOAK_SECONDS})
set_tests_properties(soak.shear_wall PROPERTIES LABELS soak TIMEOUT 3600)

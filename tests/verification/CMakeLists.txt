# Verification tests (tutorials/verification): cases with exact answers. Each
# prints its measured error and asserts what the solver reaches at a coarse,
# CI-sized spacing (the measured figure in its comment). The issue-10 targets
# at the paper's l0 = 0.004 are measured by the tutorials and
# tutorials/accuracyCost, and the README states which are met.

function(mps_verification_test name)
  add_executable(verification_${name} ${name}.cpp)
  target_link_libraries(verification_${name} PRIVATE mpsCore GTest::gtest_main)
  target_include_directories(verification_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
  target_compile_definitions(verification_${name} PRIVATE
    MPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MPS_BLOCKPARTICLES="$<TARGET_FILE:mpsBlockParticles>"
    MPS_SOLVER="$<TARGET_FILE:mpsSloshingFoam>")
  add_dependencies(verification_${name} mpsSloshingFoam mpsBlockParticles)
  gtest_discover_tests(verification_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS verification TIMEOUT 300)
endfunction()

mps_verification_test(surfaceElevationTests)
mps_verification_test(freeDecayTests)
mps_verification_test(standingWaveTests)
mps_verification_test(damBreakValidationTests)

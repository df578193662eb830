# Output tests: VTK/.pvd files (vtkWrite), restart equivalence, clean stops on
# SIGTERM/SIGINT, kill -9 safety, and the files opened in real ParaView
# (pvbatch; skipped with a message when ParaView is not installed).

set(MPS_PARAVIEW_PYTHON_DIR "${CMAKE_BINARY_DIR}/paraview-python" CACHE PATH
    "Where tests/getParaViewPython unpacked ParaView's Python modules (the ParaView test needs them)")

function(mps_output_test name)
  add_executable(output_${name} ${name}Test.cpp)
  target_link_libraries(output_${name} PRIVATE mpsFramework GTest::gtest_main)
  target_include_directories(output_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(output_${name} mpsSloshingFoam mpsBlockParticles mpsDictionary)
  target_compile_definitions(output_${name} PRIVATE
    MPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MPS_SOLVER="$<TARGET_FILE:mpsSloshingFoam>"
    MPS_BLOCKPARTICLES="$<TARGET_FILE:mpsBlockParticles>"
    MPS_DICTIONARY="$<TARGET_FILE:mpsDictionary>"
    MPS_PARAVIEW_PYTHON_DIR="${MPS_PARAVIEW_PYTHON_DIR}")
  gtest_discover_tests(output_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS output TIMEOUT 120)
endfunction()

mps_output_test(vtkWrite)
mps_output_test(restart)
mps_output_test(cellOrder)
mps_output_test(interrupt)
mps_output_test(paraview)

# Run control and data safety: the start folder on failures, restart names,
# runTimeModifiable with a broken controlDict, the log of a killed run, progress lines.
mps_output_test(runSafety)

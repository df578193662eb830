# Framework tests: dictionary grammar and errors, run-time selection, time
# folders and field files, controlDict run control, the mpsDictionary utility,
# and OpenFOAM's own tutorial dictionaries.

find_package(ZLIB QUIET)

set(MPS_OPENFOAM_EXAMPLES_DIR "${CMAKE_BINARY_DIR}/openfoam-examples" CACHE PATH
    "Where tests/getOpenFOAMExamples unpacked Debian's openfoam-examples (the test is skipped if absent)")

function(mps_framework_test name)
  add_executable(framework_${name} ${name}Test.cpp)
  target_link_libraries(framework_${name} PRIVATE mpsFramework GTest::gtest_main)
  target_include_directories(framework_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(framework_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS framework TIMEOUT 120)
endfunction()

mps_framework_test(dictionaryGrammar)
mps_framework_test(dictionaryErrors)
mps_framework_test(runTimeSelection)
mps_framework_test(timeFolders)
mps_framework_test(timeControl)

mps_framework_test(mpsDictionaryTool)
add_dependencies(framework_mpsDictionaryTool mpsDictionary)
target_compile_definitions(framework_mpsDictionaryTool PRIVATE
  MPS_DICTIONARY_EXE="$<TARGET_FILE:mpsDictionary>")

mps_framework_test(openFOAMExamples)
target_compile_definitions(framework_openFOAMExamples PRIVATE
  MPS_OPENFOAM_EXAMPLES_DIR="${MPS_OPENFOAM_EXAMPLES_DIR}")
if(ZLIB_FOUND)
  target_compile_definitions(framework_openFOAMExamples PRIVATE MPS_HAVE_ZLIB)
  target_link_libraries(framework_openFOAMExamples PRIVATE ZLIB::ZLIB)
endif()

# Convenience target: cmake --build <dir> --target frameworkTests
add_custom_target(frameworkTests DEPENDS
  framework_dictionaryGrammar framework_dictionaryErrors framework_runTimeSelection
  framework_timeFolders framework_timeControl framework_mpsDictionaryTool framework_openFOAMExamples)
mps_framework_test(robustnessDictionary)
mps_framework_test(robustnessDictionaryTool)
add_dependencies(framework_robustnessDictionaryTool mpsDictionary)
target_compile_definitions(framework_robustnessDictionaryTool PRIVATE
  MPS_DICTIONARY_EXE="$<TARGET_FILE:mpsDictionary>")
target_compile_definitions(framework_robustnessDictionary PRIVATE MPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The fuzz harness (tests/fuzz/Allrun) for a short bounded time: clang builds
# the libFuzzer targets with ASan and UBSan in build-fuzz/ next to this build.
# Allrun exits 77 (skipped) when clang is missing and cannot be installed,
# except under CI=true, where that is a failure.
add_test(NAME fuzz.dictionaryAndFieldReaders
         COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/Allrun -time 30 -build ${CMAKE_BINARY_DIR}/../build-fuzz)
set_tests_properties(fuzz.dictionaryAndFieldReaders PROPERTIES
                     LABELS fuzz TIMEOUT 900 SKIP_RETURN_CODE 77)

find_package(GTest REQUIRED)
include(GoogleTest)

# Framework tests (dictionary, run-time selection, case I/O, mpsDictionary).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/framework/CMakeLists.txt)
  add_subdirectory(framework)
endif()
# Solver tests (operators, models, physics, tutorials).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/CMakeLists.txt)
  add_subdirectory(core)
endif()

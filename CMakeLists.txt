cmake_minimum_required(VERSION 3.18)
project(mpsFoam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Applications and libraries land in platforms/, which etc/bashrc puts on PATH.
set(MPS_PLATFORM_DIR "${CMAKE_SOURCE_DIR}/platforms" CACHE PATH "Where Allwmake installs")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# hypre (BoomerAMG) is built with MPI: a serial run is a singleton MPI process.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, no C++ bindings
find_package(MPI REQUIRED COMPONENTS CXX)
find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY HYPRE REQUIRED)

add_compile_definitions(MPSFOAM_VERSION="${PROJECT_VERSION}")

add_subdirectory(src)
add_subdirectory(applications)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# mpsFramework: dictionaries, run-time selection and case I/O (no MPS physics).
file(GLOB FRAMEWORK_SOURCES CONFIGURE_DEPENDS
  dictionary/*.cpp runTimeSelection/*.cpp caseIO/*.cpp)
add_library(mpsFramework SHARED ${FRAMEWORK_SOURCES})
target_include_directories(mpsFramework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mpsFramework PUBLIC OpenMP::OpenMP_CXX)
install(TARGETS mpsFramework LIBRARY DESTINATION lib)

# mpsCore: particles, MPS operators, the model families, solvers and output.
# A shared library keeps every self-registering model in the link.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS
  particles/*.cpp mpsOperators/*.cpp ppeSource/*.cpp freeSurface/*.cpp
  pressureGradient/*.cpp particleShifting/*.cpp linearSolvers/*.cpp motion/*.cpp functionObjects/*.cpp
  output/*.cpp mpsSolver/*.cpp)
if(CORE_SOURCES)
  add_library(mpsCore SHARED ${CORE_SOURCES})
  target_include_directories(mpsCore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CHOLMOD_INCLUDE_DIR})
  target_include_directories(mpsCore PRIVATE ${HYPRE_INCLUDE_DIR})
  target_link_libraries(mpsCore PRIVATE ${HYPRE_LIBRARY} MPI::MPI_CXX)
  target_link_libraries(mpsCore PUBLIC mpsFramework Eigen3::Eigen OpenMP::OpenMP_CXX ${CHOLMOD_LIBRARY}
    VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
  install(TARGETS mpsCore LIBRARY DESTINATION lib)
endif()

# ancf: planar ANCF wire library (element, mesh, solvers, catenary builder).
# Every .c file of this folder belongs to the library.
file(GLOB ANCF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(ancf ${ANCF_SOURCES})
target_include_directories(ancf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ancf PRIVATE railode_cholmod PUBLIC ${RAILODE_LIBM})
# Threads of the fast scheme's element forces (ancfDynamicsDef.threads): OpenMP when the
# compiler has it; without it the library runs them on one thread, with the same results.
if(RAILODE_OPENMP)
  find_package(OpenMP COMPONENTS C)
  if(OpenMP_C_FOUND)
    target_link_libraries(ancf PRIVATE OpenMP::OpenMP_C)
  else()
    message(STATUS "OpenMP not found: ancfDynamicsDef.threads > 1 runs on one thread")
  endif()
endif()
# the batched element loop: sqrt as a vector instruction (errno is never read; no value changes)
set_source_files_properties(element_batch.c PROPERTIES COMPILE_OPTIONS -fno-math-errno)

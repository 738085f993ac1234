# ancf: planar ANCF wire library (element, mesh, solvers, catenary builder).
# Every .c file of this folder belongs to the library.
# OpenMP (optional): ancfDynamicsDef.threads shares the fast scheme's force pass; without it
# the pass runs on one thread, with the same bits
find_package(OpenMP COMPONENTS C)
file(GLOB ANCF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
# STATIC: why, see "Installation" in the top CMakeLists.txt.
add_library(ancf STATIC ${ANCF_SOURCES})
add_library(railode::ancf ALIAS ancf)
target_include_directories(ancf PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                       $<INSTALL_INTERFACE:${RAILODE_INSTALL_INCLUDEDIR}>)
# In the build tree the found libraries; installed, the targets railodeConfig.cmake makes
# (cmake/railodeConfig.cmake.in) and libm by name.
target_link_libraries(ancf PRIVATE $<BUILD_INTERFACE:railode_cholmod>
                           INTERFACE $<INSTALL_INTERFACE:railode::deps_cholmod>
                           PUBLIC $<BUILD_INTERFACE:${RAILODE_LIBM}> ${RAILODE_INSTALL_LIBM})
set(RAILODE_OPENMP_C_FLAGS "" PARENT_SCOPE) # for the package files (cmake/railode_package.cmake)
if(OpenMP_C_FOUND)
  target_link_libraries(ancf PUBLIC OpenMP::OpenMP_C)
  set(RAILODE_OPENMP_C_FLAGS "${OpenMP_C_FLAGS}" PARENT_SCOPE)
endif()
# the batched element loop: sqrt as a vector instruction (errno is never read; no value changes)
set_source_files_properties(element_batch.c PROPERTIES COMPILE_OPTIONS -fno-math-errno)

# For the tests: the same library with the baseline (SSE2) copy of the batched loop alone, so
# that the determinism test holds it to the same golden hashes as the copy the CPU picks.
if(RAILODE_BUILD_TESTS)
  add_library(ancf_baseline STATIC ${ANCF_SOURCES})
  target_include_directories(ancf_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(ancf_baseline PRIVATE ANCF_NO_CLONES)
  target_link_libraries(ancf_baseline PRIVATE railode_cholmod PUBLIC ${RAILODE_LIBM})
  if(OpenMP_C_FOUND)
    target_link_libraries(ancf_baseline PUBLIC OpenMP::OpenMP_C)
  endif()
endif()

# Installed: the library and its public headers (ancf_element.h, ancf_gauss.h and the
# *_internal.h are the library's own: CONTRIBUTING.md, "Headers").
install(TARGETS ancf EXPORT railodeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ancf.h ancf_catenary.h DESTINATION ${RAILODE_INSTALL_INCLUDEDIR})

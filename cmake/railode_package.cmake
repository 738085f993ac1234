# cmake/railode_package.cmake - the package files of an installed railode (included by the top
# CMakeLists.txt after the libraries; the libraries and headers install themselves):
#   <libdir>/cmake/railode/railodeConfig.cmake, ...ConfigVersion.cmake, railodeTargets*.cmake
#       find_package(railode CONFIG): railode::ancf, railode::wrcontact and (when the plugin
#       is built) railode::railode, with their dependencies found by the config file
#   <libdir>/pkgconfig/railode.pc (when the plugin is built)
include(CMakePackageConfigHelpers)

# what the config file has to find for the consumer (the build's own choices)
set(RAILODE_CONFIG_PLUGIN ${RAILODE_BUILD_PLUGIN})
# (RAILODE_OPENMP_C_FLAGS: ancf/CMakeLists.txt, RAILODE_THREAD_LIBS: contact/CMakeLists.txt)
set(RAILODE_CONFIG_OPENMP OFF)
if(RAILODE_OPENMP_C_FLAGS)
  set(RAILODE_CONFIG_OPENMP ON)
endif()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/railodeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/railodeConfig.cmake
                              INSTALL_DESTINATION ${RAILODE_INSTALL_CMAKEDIR})
# 0.x: a new minor version may change any definition struct, so only 0.1.* satisfies 0.1
write_basic_package_version_file(${PROJECT_BINARY_DIR}/railodeConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(EXPORT railodeTargets NAMESPACE railode:: DESTINATION ${RAILODE_INSTALL_CMAKEDIR})
install(FILES ${PROJECT_BINARY_DIR}/railodeConfig.cmake ${PROJECT_BINARY_DIR}/railodeConfigVersion.cmake
        DESTINATION ${RAILODE_INSTALL_CMAKEDIR})

# railode.pc: relocatable (prefix from the file's own place, ${pcfiledir}) unless the libdir
# is an absolute path.  The flags a static link needs besides pkg-config's packages:
if(RAILODE_BUILD_PLUGIN)
  if(IS_ABSOLUTE ${CMAKE_INSTALL_LIBDIR})
    set(RAILODE_PC_PREFIX ${CMAKE_INSTALL_PREFIX})
    set(RAILODE_PC_LIBDIR ${CMAKE_INSTALL_LIBDIR})
  else()
    set(RAILODE_PC_PREFIX "\${pcfiledir}")
    string(REPLACE "/" ";" parts "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
    foreach(part ${parts})
      string(APPEND RAILODE_PC_PREFIX "/..")
    endforeach()
    set(RAILODE_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  endif()
  if(IS_ABSOLUTE ${CMAKE_INSTALL_INCLUDEDIR})
    set(RAILODE_PC_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR})
  else()
    set(RAILODE_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
  endif()
  set(RAILODE_PC_LIBS_PRIVATE "-lcholmod -lliquid")
  if(RAILODE_OPENMP_C_FLAGS)
    string(APPEND RAILODE_PC_LIBS_PRIVATE " ${RAILODE_OPENMP_C_FLAGS}")
  endif()
  if(RAILODE_THREAD_LIBS)
    string(APPEND RAILODE_PC_LIBS_PRIVATE " ${RAILODE_THREAD_LIBS}")
  endif()
  if(RAILODE_LIBM)
    string(APPEND RAILODE_PC_LIBS_PRIVATE " -lm")
  endif()
  configure_file(${CMAKE_CURRENT_LIST_DIR}/railode.pc.in ${PROJECT_BINARY_DIR}/railode.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/railode.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()

# railode: the ODE glue.  Every .c file of this folder belongs to the library.
file(GLOB RO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
# STATIC: why, see "Installation" in the top CMakeLists.txt.
add_library(railode STATIC ${RO_SOURCES})
add_library(railode::railode ALIAS railode)
target_include_directories(railode PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                          $<INSTALL_INTERFACE:${RAILODE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(railode PRIVATE RAILODE_VERSION_STRING="${PROJECT_VERSION}")
# ODE, libccd, liquid-dsp: in the build tree the found libraries, installed the targets
# railodeConfig.cmake makes (ODE is public: railode.h includes ode/ode.h)
target_link_libraries(railode PUBLIC $<BUILD_INTERFACE:PkgConfig::ODE>
                                     $<INSTALL_INTERFACE:railode::deps_ode> ancf wrcontact
                                     $<BUILD_INTERFACE:${RAILODE_LIBM}> ${RAILODE_INSTALL_LIBM}
                      PRIVATE $<BUILD_INTERFACE:PkgConfig::CCD> $<BUILD_INTERFACE:railode_liquid>
                      INTERFACE $<INSTALL_INTERFACE:railode::deps_ccd>
                                $<INSTALL_INTERFACE:railode::deps_liquid>)

# Installed: the library and its public headers (not ro_internal.h).
install(TARGETS railode EXPORT railodeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES railode.h ro_stats.h ro_status.h ro_strip.h DESTINATION ${RAILODE_INSTALL_INCLUDEDIR})

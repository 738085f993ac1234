# wrcontact: wheel-rail contact library (profiles, contact search, Hertz, creep, track).
# Every .c file of this folder belongs to the library.
file(GLOB WR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
# STATIC: why, see "Installation" in the top CMakeLists.txt.
add_library(wrcontact STATIC ${WR_SOURCES})
add_library(railode::wrcontact ALIAS wrcontact)
target_include_directories(wrcontact PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${RAILODE_INSTALL_INCLUDEDIR}>)
# Threads: the Hertz shape table is made once under pthread_once (hertz.c)
find_package(Threads REQUIRED)
set(RAILODE_THREAD_LIBS "${CMAKE_THREAD_LIBS_INIT}" PARENT_SCOPE) # for railode.pc
# GSL: in the build tree pkg-config's target, installed the one railodeConfig.cmake makes
target_link_libraries(wrcontact PRIVATE $<BUILD_INTERFACE:PkgConfig::GSL> Threads::Threads
                                INTERFACE $<INSTALL_INTERFACE:railode::deps_gsl>
                                PUBLIC $<BUILD_INTERFACE:${RAILODE_LIBM}> ${RAILODE_INSTALL_LIBM})

# Installed: the library and its public headers (not wr_internal.h).
install(TARGETS wrcontact EXPORT railodeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES wr_common.h wr_creep.h wr_fast.h wr_geometry.h wr_hertz.h wr_profile.h wr_track.h
        DESTINATION ${RAILODE_INSTALL_INCLUDEDIR})

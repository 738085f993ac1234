# wrcontact: wheel-rail contact library (profiles, contact search, Hertz, creep, track).
# Every .c file of this folder belongs to the library.
file(GLOB WR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(wrcontact ${WR_SOURCES})
target_include_directories(wrcontact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Threads: the Hertz shape table is made once under pthread_once (hertz.c)
find_package(Threads REQUIRED)
target_link_libraries(wrcontact PRIVATE PkgConfig::GSL Threads::Threads PUBLIC ${RAILODE_LIBM})

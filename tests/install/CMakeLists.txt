# tests/install: railode installed into a temporary prefix and used from there as a user
# would (test_install.sh): the CMake package and pkg-config file found, demos/embed built
# standalone against them, run briefly and its figures checked.  Label "install".
# In the sanitizer build the libraries carry AddressSanitizer and UBSan calls, so the
# example is built with the same -fsanitize flags (the installed targets do not carry
# them: they are the build's options, not the libraries' usage requirements) and run under
# the sanitizers like every other test.
set(install_sanitize 0)
if(RAILODE_SANITIZE)
  set(install_sanitize 1)
endif()
add_test(NAME install.embed
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_INSTALL_LIBDIR}
                 ${CMAKE_INSTALL_INCLUDEDIR} ${CMAKE_COMMAND} ${CMAKE_C_COMPILER}
                 ${PKG_CONFIG_EXECUTABLE} ${install_sanitize})

set_tests_properties(install.embed PROPERTIES LABELS install TIMEOUT 600)

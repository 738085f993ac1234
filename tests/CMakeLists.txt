# Tests: one executable per file.  tests/<module>/test_*.c links that module's library;
# a file named test_long_*.c gets the CTest label "long" (checks that take minutes), one
# named test_validation_*.c the label "validation" (the standards' reference cases); both are
# still run by tests/run and CI (ctest -LE 'long|validation' skips them).  Data a test reads lives in tests/data/ and is reached
# through the RAILODE_TEST_DATA macro (never ../shared).
set(RAILODE_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(railode_tests subdir)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${subdir}/test_*.c)
  foreach(f ${files})
    get_filename_component(name ${f} NAME_WE)
    set(exe ${subdir}_${name})
    add_executable(${exe} ${f})
    target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${exe} PRIVATE RAILODE_TEST_DATA="${RAILODE_TEST_DATA_DIR}")
    target_link_libraries(${exe} PRIVATE ${ARGN})
    add_test(NAME ${subdir}.${name} COMMAND ${exe})
    if(name MATCHES "^test_long_")
      set_tests_properties(${subdir}.${name} PROPERTIES LABELS long TIMEOUT 1800)
    elseif(name MATCHES "^test_validation_")
      set_tests_properties(${subdir}.${name} PROPERTIES LABELS validation TIMEOUT 2400)
    else()
      set_tests_properties(${subdir}.${name} PROPERTIES LABELS unit TIMEOUT 600)
    endif()
  endforeach()
endfunction()

railode_tests(ancf ancf)
railode_tests(contact wrcontact)
# the determinism test once more against the baseline copy of the batched element loop
# (ancf/CMakeLists.txt): both copies must give the same golden hashes
add_executable(ancf_test_determinism_baseline ${CMAKE_CURRENT_SOURCE_DIR}/ancf/test_determinism.c)
target_include_directories(ancf_test_determinism_baseline PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ancf_test_determinism_baseline PRIVATE ancf_baseline)
add_test(NAME ancf.test_determinism_baseline COMMAND ancf_test_determinism_baseline)
set_tests_properties(ancf.test_determinism_baseline PROPERTIES LABELS unit TIMEOUT 600)
if(TARGET railode)
  railode_tests(plugin railode)
endif()

# The programs' command lines (tests/demos/test_cli.sh), one test per class of bad input;
# only when the programs are built.
if(RAILODE_BUILD_DEMOS)
  foreach(class help unknown missing_value repeated conflicts range underflow non_numeric
                out_exists out_force out_default out_interrupt plot_file plot_quoting
                plot_interrupt write_fail warnings profiles)
    add_test(NAME demos.cli_${class}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/test_cli.sh
                     $<TARGET_FILE_DIR:catenary> ${class})
    set_tests_properties(demos.cli_${class} PROPERTIES LABELS unit TIMEOUT 120)
  endforeach()
  # the wheelset tool's figures against hand kinematics, Kalker's linear theory, mu N
  add_test(NAME demos.wheelset
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/test_wheelset.sh
                   $<TARGET_FILE_DIR:wheelset>)
  set_tests_properties(demos.wheelset PROPERTIES LABELS unit TIMEOUT 120)
  # railsim, the integrated program: a shortened copy of the default, its folder read back
  # (railsim_folder_check: cJSON and the CSV rows), determinism, the three catenary models,
  # bad input, an interrupted run; the whole default under the label long
  if(TARGET railsim)
    add_executable(railsim_folder_check demos/railsim_folder_check.c)
    target_link_libraries(railsim_folder_check PRIVATE PkgConfig::CJSON ${RAILODE_LIBM})
    foreach(case short determinism compare badinput scenarios interrupt default)
      add_test(NAME demos.railsim_${case}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/test_railsim.sh
                       $<TARGET_FILE:railsim> $<TARGET_FILE:railsim_folder_check> ${case})
      set_tests_properties(demos.railsim_${case} PROPERTIES LABELS validation TIMEOUT 600)
    endforeach()
    set_tests_properties(demos.railsim_default PROPERTIES LABELS long)
    set_tests_properties(demos.railsim_badinput demos.railsim_scenarios PROPERTIES LABELS unit)
  endif()
endif()

# Every public header compiles on its own, included first in a file of its own (a header that
# leans on an earlier include breaks a user's program; wr_track.h once needed stddef.h).  A
# build-time check: the object library fails to build otherwise.
set(header_dirs ancf contact)
set(header_libs ancf wrcontact)
if(TARGET railode)
  list(APPEND header_dirs plugin)
  list(APPEND header_libs railode)
endif()
set(header_sources "")
foreach(dir ${header_dirs})
  file(GLOB headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.h)
  foreach(h ${headers})
    get_filename_component(hname ${h} NAME)
    if(hname MATCHES "internal")
      continue()
    endif()
    get_filename_component(stem ${h} NAME_WE)
    set(src ${CMAKE_CURRENT_BINARY_DIR}/header_check/${stem}.c)
    file(CONFIGURE OUTPUT ${src} CONTENT "#include \"${hname}\"\nint railode_header_check_${stem}(void) { return 0; }\n")
    list(APPEND header_sources ${src})
  endforeach()
endforeach()
add_library(railode_header_check OBJECT ${header_sources})
foreach(lib ${header_libs})
  target_include_directories(railode_header_check PRIVATE $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
endforeach()

# railode installed into a temporary prefix and used by a program of its own, as another ODE
# program would (tests/install: the CMake package, pkg-config, demos/embed).  Only with the
# plugin: the example is an ODE program.
if(TARGET railode)
  add_subdirectory(install)
endif()

# The teaching demos (demos/teach/): each runs into a temporary folder and its printed figure
# is checked against a reference computed by tests/demos/test_teach.sh; only when built.
if(RAILODE_BUILD_DEMOS)
  foreach(demo cantilever wave creep_curves klingel rigid_wire)
    if(TARGET teach_${demo})
      add_test(NAME demos.teach_${demo}
               COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/test_teach.sh
                       $<TARGET_FILE_DIR:teach_${demo}> ${demo})
      set_tests_properties(demos.teach_${demo} PROPERTIES LABELS unit TIMEOUT 300)
    endif()
  endforeach()
endif()

# The scenario files (demos/scenario.c): their tests run in every build with the plugin, the
# sanitizer build (RAILODE_BUILD_DEMOS=OFF) included, which then builds the scenario library
# here; tests/demos/test_scenario*.c, with the files of tests/data/scenario/.  The inputs that
# once failed a fuzz harness (tests/data/fuzz/<harness>/) are replayed through the same readers
# by tests/fuzz/replay.c (test demos.fuzz_replay_*), not only under the fuzzer.
if(TARGET railode)
  if(NOT TARGET railode_scenario)
    if(NOT TARGET PkgConfig::INIH)
      pkg_check_modules(INIH IMPORTED_TARGET inih)
      if(NOT INIH_FOUND)
        message(FATAL_ERROR "inih not found by pkg-config: install it with  apt-get install libinih-dev")
      endif()
    endif()
    add_library(railode_scenario STATIC ${PROJECT_SOURCE_DIR}/demos/scenario.c)
    target_include_directories(railode_scenario PUBLIC ${PROJECT_SOURCE_DIR}/demos)
    target_link_libraries(railode_scenario PUBLIC railode ancf wrcontact PkgConfig::INIH ${RAILODE_LIBM})
  endif()
  file(GLOB scenario_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/demos/test_scenario*.c)
  foreach(f ${scenario_tests})
    get_filename_component(name ${f} NAME_WE)
    add_executable(demos_${name} ${f})
    target_include_directories(demos_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(demos_${name} PRIVATE RAILODE_TEST_DATA="${RAILODE_TEST_DATA_DIR}")
    target_link_libraries(demos_${name} PRIVATE railode_scenario)
    add_test(NAME demos.${name} COMMAND demos_${name})
    set_tests_properties(demos.${name} PROPERTIES LABELS unit TIMEOUT 600)
  endforeach()
  add_executable(fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay.c
                             ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_scenario.c
                             ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_profile.c)
  target_compile_definitions(fuzz_replay PRIVATE RAILODE_FUZZ_REPLAY=1)
  target_link_libraries(fuzz_replay PRIVATE railode_scenario)
  foreach(harness scenario profile)
    add_test(NAME demos.fuzz_replay_${harness}
             COMMAND fuzz_replay ${harness} ${RAILODE_TEST_DATA_DIR}/fuzz/${harness})
    set_tests_properties(demos.fuzz_replay_${harness} PROPERTIES LABELS unit TIMEOUT 300)
  endforeach()
endif()

# The fuzz harnesses (libFuzzer, clang only): README "Fuzzing".  RAILODE_FUZZ instruments the
# readers' libraries for coverage (fuzzer-no-link) with AddressSanitizer and UBSan and builds
# tests/fuzz_scenario and tests/fuzz_profile.
option(RAILODE_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs CC=clang)" OFF)
if(RAILODE_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAILODE_FUZZ needs clang (libFuzzer): configure with CC=clang")
  endif()
  if(NOT TARGET railode_scenario)
    message(FATAL_ERROR "RAILODE_FUZZ needs the plugin (RAILODE_BUILD_PLUGIN=ON)")
  endif()
  set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  foreach(lib ancf wrcontact railode railode_scenario)
    target_compile_options(${lib} PRIVATE ${fuzz_flags})
    # what else links them (tests, programs) needs the sanitizers' runtime
    target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
  endforeach()
  foreach(harness scenario profile)
    add_executable(fuzz_${harness} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${harness}.c)
    target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${harness} PRIVATE railode_scenario)
  endforeach()
endif()

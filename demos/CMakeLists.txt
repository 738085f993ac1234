# Programs.  railode_demo(name lib...) builds demos/<name>.c when it exists, so a program
# can be added by dropping its file here and naming it below.  Every program links
# railode_cli (cli.h: option parsing, number parsing, exit codes, clock).
add_library(railode_cli STATIC cli.c)
target_include_directories(railode_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(railode_cli PUBLIC ${RAILODE_LIBM})

function(railode_demo name)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.c)
    add_executable(${name} ${name}.c)
    target_link_libraries(${name} PRIVATE railode_cli ${ARGN})
  endif()
endfunction()

railode_demo(catenary ancf)            # EN 50318 catenary: form finding, static report, moving load
railode_demo(bench_catenary ancf)      # benchmark: wall time per macro step, real-time factor
railode_demo(creep wrcontact)          # creep forces of any method, single values or curves
railode_demo(conicity wrcontact)       # contact geometry functions and equivalent conicity
railode_demo(bench_contact wrcontact)  # benchmark: cost and accuracy of the contact evaluation
railode_demo(wheelset wrcontact)       # one wheelset pose: contact points, Hertz, creepages, forces
if(TARGET railode)
  railode_demo(en50318 railode)          # EN 50318 reference case: pantograph + catenary, ranges
  railode_demo(bench_pantograph railode) # benchmark: the EN 50318 run, fast and reference schemes
  railode_demo(bench_vehicle railode)    # benchmark: the vehicle alone on its track; critical speed
endif()
add_subdirectory(embed)  # a user's own ODE program linking railode (demos/embed/CMakeLists.txt)

add_subdirectory(teach)

# The scenario files of railsim (scenario.h): the table of keys, the INI reader (inih), the
# dump, the presets and the checks.  A library of its own so that railsim, the tests and the
# fuzz harnesses link the same code.
if(TARGET railode)
  add_library(railode_scenario STATIC scenario.c)
  target_include_directories(railode_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(railode_scenario PUBLIC railode ancf wrcontact PkgConfig::INIH ${RAILODE_LIBM})
endif()

# railsim, the integrated simulation (scenario files: railode_scenario, scenario.c)
if(TARGET railode_scenario)
  execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} describe --always --dirty --abbrev=12
                  OUTPUT_VARIABLE RAILSIM_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET RESULT_VARIABLE _railsim_git)
  if(NOT _railsim_git EQUAL 0 OR NOT RAILSIM_REVISION)
    set(RAILSIM_REVISION "unknown")
  endif()
  railode_demo(railsim railode_scenario railode PkgConfig::INIH PkgConfig::CJSON)
  target_compile_definitions(railsim PRIVATE RAILSIM_REVISION="${RAILSIM_REVISION}")
endif()

# The teaching demos (README "Teaching examples"): one file each, teach_<name>.c, sharing
# teach.c (run folder, gnuplot) with cli.c.  railode_demo() is demos/CMakeLists.txt's.
add_library(railode_teach STATIC teach.c)
target_include_directories(railode_teach PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(railode_teach PUBLIC railode_cli)

railode_demo(teach_cantilever railode_teach ancf)    # ANCF cantilever against Euler-Bernoulli
railode_demo(teach_wave railode_teach ancf)          # a wave on a tensioned wire: sqrt(T / rho A)
railode_demo(teach_creep_curves railode_teach wrcontact) # creep-force curves: linear, FASTSIM, Polach
if(TARGET railode)
  railode_demo(teach_klingel railode_teach railode)     # a free wheelset's Klingel oscillation
  railode_demo(teach_rigid_wire railode_teach railode)  # pantograph on a rigid vs a flexible wire
endif()

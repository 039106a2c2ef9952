flisp_component(flisp_sim_clock SOURCES sim_clock.cc lockstep_barrier.cc)

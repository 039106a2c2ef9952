# The `world` parameter of the sim/ components, with the framework's errors.
flisp_library(flisp_sim_world_config SOURCES world_parameter.cc LIBS flisp_sim_world flisp_core)

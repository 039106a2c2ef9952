# flisp_supervisor: starts, restarts and stops child processes for `flisp launch`
# (plain POSIX, no DDS), and removes Fast DDS shared-memory files they leave.
flisp_library(flisp_supervisor
  SOURCES process_supervisor.cc shm_leftovers.cc
  LIBS flisp_core)

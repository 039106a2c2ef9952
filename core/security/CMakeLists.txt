# DDS Security files (docs/security.md): their layout, and `flisp security init`,
# which makes them with the openssl command. No DDS here; the runtime loads them.
flisp_library(flisp_security SOURCES security_files.cc security_init.cc)

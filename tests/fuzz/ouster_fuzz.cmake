# The Ouster driver's packet and pcap paths (components/ouster_os1), with their
# standalone driver; their seeds are made in code from the simulator's packets.
foreach(target packets pcap)
  set(source ouster_packet_fuzz.cc)
  if(target STREQUAL "pcap")
    set(source ouster_pcap_fuzz.cc)
  endif()
  flisp_fuzz_driver(ouster_${target}_fuzz_driver ${source} LIBS flisp_ouster_os1 flisp_ouster_test_support)
  add_test(NAME fuzz_ouster_${target}_short
    COMMAND ouster_${target}_fuzz_driver --seconds 15 --mutations 1000000 --seed 1
      --save-crash ${CMAKE_CURRENT_BINARY_DIR}/ouster_${target}_fuzz_crash.bin)
  set_tests_properties(fuzz_ouster_${target}_short PROPERTIES TIMEOUT 120 LABELS fuzz
    PASS_REGULAR_EXPRESSION "no crash")
endforeach()
